"""Terminal progress for long native work: a bar on stderr, Ctrl-C cancels (bpy-free)."""
import signal
import sys
import time


class TerminalProgress:
    """Callable passed as ``progress=``; returns False after Ctrl-C so the native side stops.

    Use as a context manager: it installs a SIGINT handler for its lifetime.
    """

    _late_cancel = False  # a Ctrl-C the finished step did not see: the next step cancels at its start

    def __init__(self, label, stream=None, enabled=None):
        self.label = label
        self.stream = stream or sys.stderr
        self.enabled = self.stream.isatty() if enabled is None else enabled
        self.cancelled = False
        self._last = 0.0
        self._start = time.monotonic()
        self._previous_handler = None

    def __enter__(self):
        if TerminalProgress._late_cancel:  # Ctrl-C came after the last step's final progress check
            TerminalProgress._late_cancel = False
            from .errors import Cancelled
            raise Cancelled("cancelled")
        try:
            self._previous_handler = signal.signal(signal.SIGINT, self._on_sigint)
        except ValueError:  # not the main thread
            self._previous_handler = None
        return self

    def __exit__(self, exc_type, exc, tb):
        if self._previous_handler is not None:
            signal.signal(signal.SIGINT, self._previous_handler)
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()
        if self.cancelled and exc_type is None:
            # Ctrl-C after the work's last progress check: the step is complete (its file may be in
            # place), so the cancel lands at the next step, not here; if none follows, the work is done.
            TerminalProgress._late_cancel = True
        return False

    def _on_sigint(self, signum, frame):
        self.cancelled = True

    def __call__(self, fraction):
        now = time.monotonic()
        if self.enabled and (now - self._last > 0.1 or fraction >= 1.0):
            self._last = now
            width = 30
            filled = int(width * fraction)
            self.stream.write("\r%s [%s%s] %3d%% %.1fs" % (
                self.label, "#" * filled, "." * (width - filled), int(100 * fraction),
                now - self._start))
            self.stream.flush()
        return not self.cancelled


class deferred_interrupt:
    """Holds Ctrl-C back while a block runs that must not be cut (an import whose C code prints a
    traceback when interrupted, a rename); raises KeyboardInterrupt after it if one came.
    Only on the main thread (elsewhere a no-op)."""

    def __enter__(self):
        self._pending = False
        try:
            self._previous = signal.signal(signal.SIGINT, self._hold)
        except ValueError:  # not the main thread
            self._previous = None
        return self

    def _hold(self, signum, frame):
        self._pending = True

    def __exit__(self, exc_type, exc, tb):
        if self._previous is not None:
            signal.signal(signal.SIGINT, self._previous)
            if self._pending and exc_type is None:
                raise KeyboardInterrupt
        return False
