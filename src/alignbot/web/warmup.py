"""Loading the models before the first request: ``alignbot serve`` calls this at start-up.

The sentence encoder (a numpy backend for a few texts, torch for a batch such as a large
scene's object names; ~8 s to import and load on 2 cores), the trained language heads that
read requests and reminders, and the safety tables are loaded on first use; without a
warm-up, the first member to plan after a start waits for all of it (9.5 s for a 500-object
request on 2 cores, against 0.3 s for the next one; 2.1 s with it). The warm-up plans a
small made-up request and reads one reminder, offline, recording nothing; remote backends
(a model server) are not called.
"""

from __future__ import annotations

import logging
import time
from typing import TYPE_CHECKING

from alignbot.types import Scene

if TYPE_CHECKING:
    from alignbot.web.services import Backend

log = logging.getLogger(__name__)
# a made-up member: the warm-up retrieves nothing and records nothing
WARM_USER = "warm-up"
WARM_TASK = "put the cup in the fridge and heat it"
WARM_REMINDER = "never put the cup in the fridge"
WARM_SCENE = Scene.model_validate(
    {
        "scene": "kitchen",
        "objects": [
            {"name": "counter"},
            {"name": "fridge", "states": ["closed"]},
            {"name": "microwave", "states": ["closed", "off"]},
            {"name": "cup", "category": "kitchenware", "location": "counter"},
        ],
    }
)
_OFFLINE_PLANNERS = ("symbolic", "pddl")
_OFFLINE_CUES = ("memory", "none")
_OFFLINE_READERS = ("offline", "grammar")


def warm_up(backend: Backend) -> float:
    """Load what planning and reading need on ``backend``'s thread; the seconds it took.

    A failure is logged, never raised: the server still starts, and the first request loads
    what is missing (or reports the backend's error) as it did before.
    """
    start = time.monotonic()
    try:
        from alignbot.language.encoder import TORCH_BATCH, shared_encoder

        encoder = shared_encoder()
        if encoder.available:
            encoder.encode([WARM_TASK])  # one text: the numpy backend
            # a batch as large as a big scene's names: the torch backend, where it is used
            encoder.encode([f"warm-up object {i}" for i in range(TORCH_BATCH)])
        assistant = backend.assistant
        config = assistant.config
        if config.planner in _OFFLINE_PLANNERS and config.cues in _OFFLINE_CUES:
            assistant.propose(WARM_USER, WARM_TASK, WARM_SCENE)
        if config.interpreter in _OFFLINE_READERS:
            assistant.interpreter.interpret(WARM_REMINDER, user=WARM_USER, scene=WARM_SCENE)
    except Exception as error:  # the warm-up is an optimisation: never a reason not to start
        log.warning("warm-up failed (the first request loads the models instead): %s", error)
    took = time.monotonic() - start
    log.info("models loaded in %.1f s", took)
    return took
