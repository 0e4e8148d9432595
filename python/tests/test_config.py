"""thirdeye.Config: load, merge, set, typed get, to_dict."""

import pytest

import thirdeye
from conftest import ROOT


def test_load_merge_set_get(tmp_path):
    a = tmp_path / "a.plf"
    a.write_text("tracker = { fov = 50; backend = aruco; ids = 1, 2, 3; }\ninput = { mode = synthetic; }\n")
    b = tmp_path / "b.plf"
    b.write_text("tracker = { fov = 62.5; filter = { enabled = true; } }\n")
    cfg = thirdeye.Config(a)
    cfg.load(b)
    assert cfg.get("tracker.fov") == 62.5
    assert cfg.get("tracker.ids") == [1, 2, 3]
    assert cfg.get("tracker.filter.enabled") is True
    assert cfg["tracker.backend"] == "aruco"
    assert cfg.location("tracker.fov") == f"{b}:1:13"
    cfg.set("tracker.fov", 55)
    assert cfg.get("tracker.fov") == 55 and isinstance(cfg.get("tracker.fov"), int)
    assert isinstance(cfg.get("tracker.fov", float), float)
    assert cfg.get("tracker.nothing", default=7) == 7
    assert "tracker.fov" in cfg and "tracker.nothing" not in cfg
    d = cfg.to_dict()
    assert d == {"tracker": {"fov": 55, "backend": "aruco", "ids": [1, 2, 3],
                             "filter": {"enabled": True}},
                 "input": {"mode": "synthetic"}}
    assert cfg.get("tracker.filter") == {"enabled": True}
    assert thirdeye.Config.from_string(cfg.to_plf()) == cfg
    other = thirdeye.Config.from_string("tracker = { near = 0.5; }")
    cfg.merge(other)
    assert cfg["tracker.near"] == 0.5
    cfg.apply_override("tracker.far=9")
    assert cfg["tracker.far"] == 9
    cfg["tracker.aruco.dictionary"] = "DICT_4X4_50"
    assert "tracker.aruco.dictionary" in cfg.keys()
    assert cfg.remove("tracker.near") and not cfg.remove("tracker.near")
    out = tmp_path / "out.plf"
    cfg.save(out)
    assert thirdeye.Config(out) == cfg


def test_the_tracker_reads_the_config_and_keyword_overrides():
    cfg = thirdeye.Config.from_string("tracker = { fov = 50; near = 0.5; }")
    t = thirdeye.Tracker(cfg, far=20, aruco={"dictionary": "DICT_4X4_50"})
    assert t.config["tracker.fov"] == 50
    assert t.config["tracker.far"] == 20
    assert t.config["tracker.aruco.dictionary"] == "DICT_4X4_50"
    assert t.config["tracker.aruco.cornerrefinement"] == "edges"  # defaults filled
    assert t.backend == "aruco"
    assert thirdeye.Tracker(backend="apriltag").backend == "apriltag"


def test_framework_configs_are_accepted():
    # The demos' files carry render, effects, ... groups: only input and tracker are read.
    plfs = sorted((ROOT / "configs").glob("*.plf"))
    if not plfs:
        pytest.skip("no configs/*.plf")
    for plf in plfs[:5]:
        thirdeye.Tracker(thirdeye.Config(plf), calibrationfile="")


def test_defaults():
    d = thirdeye.Config.defaults()
    assert d["tracker.backend"] == "aruco" and d["input.mode"] == "synthetic"
