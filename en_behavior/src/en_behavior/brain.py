"""The brain loop: sensor integration, then behaviours, then the body (SPEC 1b).

As in BORG, one loop ticks at a fixed rate. Each tick first integrates what the
sensors delivered into the central memory, then ticks the top-level behaviour (which
ticks its sub-behaviours), then lets the body act on what the behaviours asked for
(e.g. send the queued commands to the executors). The loop is driven by a
:class:`~en_behavior.clock.Clock` and a sleep function, so it runs on wall time, ROS
(simulated) time, or a fake clock in tests.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence

from en_behavior.behaviour import Behaviour
from en_behavior.clock import Clock
from en_behavior.memory import Memory
from en_behavior.state import BehaviourState

SensorIntegration = Callable[[Memory], None]
"""Moves what a perception source delivered since the last tick into the memory."""
BodyStep = Callable[[], None]
"""Carries out what the behaviours decided in this tick."""


class Brain:
    """Ticks one top-level behaviour at ``rate`` Hz."""

    def __init__(
        self,
        root: Behaviour,
        memory: Memory,
        rate: float = 10.0,
        sensors: Sequence[SensorIntegration] = (),
        body: Sequence[BodyStep] = (),
    ) -> None:
        if not rate > 0:
            raise ValueError(f"the brain's tick rate must be positive, got {rate} Hz")
        self.root = root
        self.memory = memory
        self.rate = rate
        self.sensors = tuple(sensors)
        self.body = tuple(body)
        self.ticks = 0
        self.lock = threading.Lock()
        """Held during a tick: other threads (a service) read a consistent state under it."""

    @property
    def clock(self) -> Clock:
        return self.memory.clock

    @property
    def period(self) -> float:
        """Seconds between two ticks."""
        return 1.0 / self.rate

    def start(self) -> None:
        """Set up and start the top-level behaviour."""
        self.root.setup(self.memory, self.clock)
        self.root.start()

    def tick(self) -> None:
        """One pass: sensor integration, behaviours, body."""
        with self.lock:
            for integrate in self.sensors:
                integrate(self.memory)
            if self.root.state is BehaviourState.RUNNING:
                self.root.tick()
            for act in self.body:
                act()
            self.ticks += 1

    def run(
        self,
        sleep: Callable[[float], None],
        should_stop: Callable[[], bool] = lambda: False,
    ) -> None:
        """Tick until the top-level behaviour ended or ``should_stop()``.

        ``sleep(seconds)`` waits on the brain's clock. A tick that overruns its period
        is followed at once by the next one, and the schedule restarts from there
        (no burst of catch-up ticks).
        """
        if self.root.state is BehaviourState.IDLE:
            self.start()
        next_tick = self.clock.now()
        while not should_stop() and not self.root.state.is_ended:
            self.tick()
            next_tick += self.period
            delay = next_tick - self.clock.now()
            if delay > 0:
                sleep(delay)
            else:
                next_tick = self.clock.now()
