"""Native work on a worker thread, driven by a modal operator (bpy only on the main thread).

A NativeJob runs `work(progress)` on a thread; `progress(f)` stores f and returns False once
cancel() was called, which makes the native side raise Cancelled. The operator polls the job
from a timer, shows progress, and applies the result on the main thread.
"""
import threading

import bpy
from bpy.props import FloatProperty


class NativeJob:
    def __init__(self, work):
        self._work = work
        self.fraction = 0.0
        self.result = None
        self.error = None
        self._cancel = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def start(self):
        self._thread.start()
        return self

    def _progress(self, fraction):
        self.fraction = float(fraction)
        return not self._cancel.is_set()

    def _run(self):
        try:
            self.result = self._work(self._progress)
        except BaseException as exc:  # reported on the main thread, never raised into Blender
            self.error = exc

    def cancel(self):
        self._cancel.set()

    @property
    def done(self):
        return not self._thread.is_alive()


class ModalJobMixin:
    """Mixin for operators: start_job(context, work) in invoke(); finish_job(context, result)."""

    _job = None
    _timer = None

    def start_job(self, context, work, label):
        self._label = label
        self._job = NativeJob(work).start()
        wm = context.window_manager
        self._timer = wm.event_timer_add(0.1, window=context.window)
        wm.progress_begin(0.0, 1.0)
        wm.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def _end(self, context):
        wm = context.window_manager
        wm.event_timer_remove(self._timer)
        wm.progress_end()
        if context.area:
            context.area.header_text_set(None)
        context.workspace.status_text_set(None)

    def modal(self, context, event):
        job = self._job
        if event.type == "ESC":
            job.cancel()
        if event.type != "TIMER":
            return {"RUNNING_MODAL"}
        context.window_manager.progress_update(job.fraction)
        context.workspace.status_text_set("%s: %d%% (Esc to cancel)" % (self._label, 100 * job.fraction))
        if not job.done:
            return {"RUNNING_MODAL"}
        self._end(context)
        from ..errors import Cancelled

        if isinstance(job.error, Cancelled):
            self.report({"WARNING"}, "%s cancelled; nothing was changed" % self._label)
            return {"CANCELLED"}
        if job.error is not None:
            self.report({"ERROR"}, str(job.error))
            return {"CANCELLED"}
        try:
            return self.finish_job(context, job.result)
        except Exception as exc:  # never let an exception escape into Blender
            self.report({"ERROR"}, "%s failed: %s" % (self._label, exc))
            return {"CANCELLED"}


def run_sync(op, context, work, label):
    """Background mode and scripts: run `work` on this thread with the same reporting as modal.

    An operator property `cancel_after` >= 0 makes the progress callback cancel once it reaches
    that fraction (how tests check that a cancelled job leaves the scene unchanged).
    """
    from ..errors import Cancelled

    stop_at = getattr(op, "cancel_after", -1.0)

    def progress(fraction):
        return not (0.0 <= stop_at <= fraction)

    try:
        result = work(progress)
    except Cancelled:
        op.report({"WARNING"}, "%s cancelled; nothing was changed" % label)
        return {"CANCELLED"}
    except Exception as exc:  # reported, never raised into Blender
        op.report({"ERROR"}, str(exc))
        return {"CANCELLED"}
    try:
        return op.finish_job(context, result)
    except Exception as exc:
        op.report({"ERROR"}, "%s failed: %s" % (label, exc))
        return {"CANCELLED"}


def require_native():
    """Raises ValueError saying why the native module is missing (build it: scripts/setup.sh)."""
    from .. import native

    reason = native.missing_reason()
    if reason:
        raise ValueError(reason)


class Operator:
    """The base of the operators that change the scene on the main thread; subclasses write

    run(context) -> None or a status set: raise ValueError to refuse (its message is reported and
        the operator cancels, so raise before changing anything); None means {"FINISHED"}.
    One undo step each (override bl_options where an operator must not push one); with
    `needs_native` the operator refuses first when the native module is missing.
    """

    bl_options = {"REGISTER", "UNDO"}
    needs_native = False

    def run(self, context):
        raise NotImplementedError

    def execute(self, context):
        try:
            if self.needs_native:
                require_native()
            status = self.run(context)
        except ValueError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        except Exception as exc:  # a bug: reported, never raised into Blender as a traceback
            self.report({"ERROR"}, "%s failed: %s: %s" % (self.bl_label, type(exc).__name__, exc))
            return {"CANCELLED"}
        return {"FINISHED"} if status is None else status


class JobOperator(ModalJobMixin, Operator):
    """The base of every operator that runs native work; subclasses write three steps:

    prepare(context) -> (work, label): main thread, validates and gathers plain data; a ValueError
        refuses with its message, before anything changes.
    work(progress) -> result: no bpy; on a worker thread under a window (progress in the status
        bar, Esc cancels), in this thread in background mode.
    finish_job(context, result) -> {"FINISHED"}: main thread, puts the result in the scene.
    A refusal, failure or cancel is reported and leaves the scene as it was. `cancel_after` >= 0
    cancels once progress reaches it (how the tests check that).
    """

    needs_native = True
    cancel_after: FloatProperty(default=-1.0, options={"HIDDEN", "SKIP_SAVE"})

    def prepare(self, context):
        raise NotImplementedError

    def run(self, context):
        try:
            work, label = self.prepare(context)
        except ValueError:
            raise
        except Exception as exc:  # a bug: reported, never raised into Blender; nothing changed yet
            raise ValueError("%s failed: %s: %s" % (self.bl_label, type(exc).__name__, exc)) from exc
        return run_job(self, context, work, label)


def run_job(op, context, work, label):
    """Modal with a window (worker thread, Esc cancels), synchronous in background mode."""
    if context.window is not None and not bpy.app.background:
        return op.start_job(context, work, label)
    return run_sync(op, context, work, label)
