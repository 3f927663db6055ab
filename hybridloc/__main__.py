import sys

from hybridloc.cli.main import main

sys.exit(main())
