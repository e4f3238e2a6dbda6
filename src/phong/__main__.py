import sys

from phong.cli import main

sys.exit(main())
