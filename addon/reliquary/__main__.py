import signal
import sys

try:
    from .cli import main
except KeyboardInterrupt:  # Ctrl-C while the modules load: still no traceback
    sys.stderr.write("reliquary: cancelled\n")
    sys.exit(130)

code = main()
signal.signal(signal.SIGINT, signal.SIG_IGN)  # the work is done: a late Ctrl-C must not kill the exit
sys.exit(code)
