"""api.Session: composes once per override list, hands out copies, runs pipelines with warm
components; its errors are one line naming the key; nodes carry their labels after reasoning."""
from __future__ import annotations

import pytest
from omegaconf import OmegaConf
from omegaconf.errors import ReadonlyConfigError

from shapegrasp.api import Session, compose_config
from shapegrasp.errors import ConfigError


def _plain(cfg):
    return OmegaConf.to_container(cfg, resolve=False)


def test_a_session_composes_each_override_list_once_and_hands_out_copies(monkeypatch):
    import shapegrasp.api as api

    calls = []
    real = api.compose_config
    monkeypatch.setattr(api, "compose_config", lambda ovs=(): calls.append(list(ovs)) or real(ovs))
    session = Session(["decomp=2d"])
    assert session.config.selector.source == "2d"
    a = session.compose(["selector.source=3d", "decomp=3d"])
    b = session.compose(["selector.source=3d", "decomp=3d"])
    assert calls == [["decomp=2d"], ["decomp=2d", "selector.source=3d", "decomp=3d"]]
    assert a is not b and _plain(a) == _plain(b)
    a.task = "changed"  # a copy may be changed ...
    assert session.compose(["selector.source=3d", "decomp=3d"]).task != "changed"  # ... the cache is not
    with pytest.raises(ReadonlyConfigError):
        session.config.task = "changed"


def test_request_values_on_a_copy_equal_composing_them_as_overrides():
    session = Session(["scene=sim"])
    values = {"scene.object": "mug_02", "object": "mug", "task": "it's hot: hand it over",
              "object_attributes": ["hot"], "robot.gripper_max_width_cm": 6.5}
    overrides = ["scene.object=mug_02", "object=mug", "task='it\\'s hot: hand it over'",
                 "object_attributes=[hot]", "robot.gripper_max_width_cm=6.5"]
    got = _plain(session.request_config(values))
    want = _plain(compose_config(["scene=sim", *overrides]))
    assert got == want


@pytest.mark.parametrize("values,needle", [
    ({"scene.objekt": "mug_02"}, "unknown key 'scene.objekt': scene (sim) has no key 'objekt'; did you mean scene.object"),
    ({"robot.gripper_max_width_cm": "wide"}, "invalid value 'wide' for 'robot.gripper_max_width_cm'"),
])
def test_a_request_value_that_does_not_fit_is_one_line_naming_the_key(values, needle):
    with pytest.raises(ConfigError) as err:
        Session(["scene=sim"]).request_config(values)
    assert needle in str(err.value) and "\n" not in str(err.value)


@pytest.mark.parametrize("override,needle", [
    ("decomposer_2d.gamma_strat=0.1", "did you mean decomposer_2d.gamma_start"),
    ("selector.omga=3", "did you mean selector.omega"),
    ("sed=3", "the root config has no key 'sed'; did you mean seed?"),
    ("llm=gtp4", "unknown llm option 'gtp4'; did you mean gpt4?"),
    ("decomposer_2d.gamma_start=abc", "invalid value 'abc' for 'decomposer_2d.gamma_start': a str is not a float"),
])
def test_a_bad_override_is_one_line_with_the_nearest_names(override, needle):
    with pytest.raises(ConfigError) as err:
        Session([override]).config
    assert needle in str(err.value) and "\n" not in str(err.value)


def test_a_secret_given_as_an_override_is_never_repeated():
    with pytest.raises(ConfigError) as err:
        Session(["llm=gpt4", "llm.api_key=sk-live-abcdefgh12345"]).config
    assert "sk-live" not in str(err.value) and "never put a secret in the config" in str(err.value)


def test_the_planner_and_result_see_labelled_nodes_and_components_stay_warm(tmp_path):
    with Session([f"cache_dir={tmp_path / 'cache'}", "pictures=false"]) as session:
        out = session.run(None, tmp_path / "run1", write_pictures=False)
        labels = out.result["labels"]
        assert labels and {n["id"]: n["label"] for n in out.result["nodes"]} == labels
        assert out.artifacts["grasp"].label == labels[out.artifacts["grasp"].node_id]
        backend = session.components.describe()["llm"]
        out2 = session.run(session.request_config({"task": "pick up"}), tmp_path / "run2", write_pictures=False)
        assert out2.result["task"] == "pick up" and session.components.describe()["llm"] == backend
    assert session.components.describe() == {}  # closed
