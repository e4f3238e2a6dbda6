"""The fragment stage (GL 2.1 §3.8-§4.1): per-fragment operations in submission order."""
