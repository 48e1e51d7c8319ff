import sys

try:
    from .cli import main
except KeyboardInterrupt:  # Ctrl-C while the modules load: still no traceback
    sys.stderr.write("reliquary: cancelled\n")
    sys.exit(130)

sys.exit(main())
