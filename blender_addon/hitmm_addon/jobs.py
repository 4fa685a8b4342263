"""A model call on a worker thread (the native calls release the GIL, so Blender's UI keeps
running), with progress and cancellation through hitmm's progress callback; and the add-on's
running job, one at a time, kept here for the session (the operators set it, the panel and the
scene's read-only status properties read it). No bpy."""
import threading

running = None  # the Job the add-on is running now, or None


class Job:
    def __init__(self, work, label="Working"):
        """work(progress) -> result; progress(fraction, stage) returns False once cancelled;
        label names the job in its status text."""
        self._work = work
        self.label = label
        self.fraction = 0.0
        self.stage = "starting"
        self.result = None
        self.error = None
        self.cancelled = False
        self._done = threading.Event()
        self._thread = None

    def progress(self, fraction, stage=""):
        self.fraction, self.stage = float(fraction), stage or self.stage
        return not self.cancelled

    def cancel(self):
        self.cancelled = True

    def run(self):
        try:
            self.result = self._work(self.progress)
        except BaseException as e:  # handed to the main thread, which reports it
            self.error = e
        finally:
            self._done.set()
        return self

    def start(self):
        self._thread = threading.Thread(target=self.run, name="hitmm job", daemon=True)
        self._thread.start()
        return self

    @property
    def text(self):
        """What the job is doing, for a status line: "Generating: sampling 40%"."""
        return f"{self.label}: {self.stage} {100 * self.fraction:.0f}%" + (" (cancelling)" if self.cancelled else "")

    @property
    def done(self):
        return self._done.is_set()

    def wait(self, timeout=None):
        return self._done.wait(timeout)
