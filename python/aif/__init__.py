"""aif: the hybrid active-inference robot of "A Hybrid Active Inference Agent in a 3D Physical
World" (C++ on Bullet), driven, inspected and extended from Python.

    import aif
    ep = aif.Episode(aif.Config(), aif.Scene.default(), seed=3)
    ep.run()
    print(ep.summary()["success"], ep.summary()["path_length_m"])

The classes are thin bindings of the C++ library (libaif): the same config checks, the same
episode loop and the same summary as the `aif` command line. Bad input raises ValueError with
the CLI's one-line message. See aif.gym for a Gymnasium-style environment, aif.Renderer for
frames of the offscreen renderer.
"""

from ._aif import (  # noqa: F401
    MODEL_FIELDS,
    STATE_FIELDS,
    Belief,
    Command,
    Config,
    Episode,
    Evaluation,
    MotionParams,
    Observation,
    PlanarState,
    Planner,
    PlanningContext,
    Rollout,
    Scene,
    StepRecord,
    Voice,
)

if hasattr(_aif, "Renderer"):  # built with the renderer (AIF_BUILD_RENDER)
    from ._aif import Renderer  # noqa: F401

__all__ = [
    "Belief", "Command", "Config", "Episode", "Evaluation", "MODEL_FIELDS", "MotionParams",
    "Observation", "PlanarState", "Planner", "PlanningContext", "Rollout", "STATE_FIELDS",
    "Scene", "StepRecord", "Voice",
] + (["Renderer"] if hasattr(_aif, "Renderer") else [])
