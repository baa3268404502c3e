"""The map picture's title says the wrench's axes as the map's JSON gives them (wrench_frame),
and the tool point's frame apart from the load's (the title once said "platform frame" for a
base-frame force)."""
from msa_stiffness.plot import map_title


def meta(**extra):
    base = {"design": "d", "mode": "+++", "grid": [{"axis": "y"}, {"axis": "x"}],
            "indices": ["deflection"], "wrench": [0, 0, -20, 0, 0, 0], "point": "tool",
            "tool_point": [0, 0, 0.08]}
    base.update(extra)
    return base


def test_title_names_the_frame_of_the_wrench():
    assert "N m in platform axes" in map_title(meta(wrench_frame="platform"))
    base = map_title(meta(wrench_frame="base"))
    assert "N m in base axes" in base
    assert "platform frame" not in base
    assert "(0, 0, 80) mm of the platform" in base
    # Maps written before wrench_frame: the base's axes, as then.
    assert "in base axes" in map_title(meta())
