"""The run's pictures (mask.png, overlay.png, shapes.png, parts_2d.png, parts_3d.png): one id per part
(the graph's node ids on the chosen decomposition's parts, "2D part i"/"3D part i" on the other),
titles with the object and the task, the in-points, and the overlay's grasp marks (approach,
opening, the contacts and the parts they lie on). One run per frame: the bundled sample (the
default config) and the real knife frame (tests/data/shapegrasp_knife)."""
from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

from support.run_frames import FRAMES, run_frame

from shapegrasp.drawing import approach_arrow, contact_node_ids, contact_pixels
from shapegrasp.picture_parts import decomposition_picture, part_labels, part_node_ids, shapes_picture
from shapegrasp.picture_titles import CONTACT_COLOR, IN_POINT_COLOR, short_reason
from shapegrasp.run_pictures import mask_picture, overlay_picture


@pytest.fixture(scope="module", params=sorted(FRAMES))
def run(request, tmp_path_factory):
    return run_frame(request.param, tmp_path_factory.mktemp(f"pictures_{request.param}"))


def _png(run, name: str) -> np.ndarray:
    img = cv2.imread(str(run.run_dir / name), cv2.IMREAD_COLOR)
    assert img is not None, name
    return img[..., ::-1]


def _decompositions(run):
    a = run.artifacts
    return {k: a[k] for k in ("parts_2d", "parts_3d") if a.get(k) is not None and a[k].available}


def _pictures(run):
    """Each picture file and the Picture its function makes from the run's artifacts."""
    a = run.artifacts
    out = {"mask.png": mask_picture(a["observation"], a["mask"]), "overlay.png": overlay_picture(a),
           "shapes.png": shapes_picture(a["observation"], a["graph"], a["parts"])}
    for key, d in _decompositions(run).items():
        out[f"{key}.png"] = decomposition_picture(a["observation"], d, a["parts"], a["graph"])
    return out


def test_the_picture_files_are_the_titled_pictures(run):
    pictures = _pictures(run)
    assert {"mask.png", "overlay.png", "shapes.png", "parts_2d.png", "parts_3d.png"} <= set(pictures)
    for name, pic in pictures.items():
        got = _png(run, name)
        assert got.shape == pic.image.shape, name
        assert np.array_equal(got, pic.image), name  # what the run wrote is this picture


def test_the_chosen_decompositions_parts_carry_the_graphs_node_ids(run):
    a = run.artifacts
    graph, selected = a["graph"], a["parts"]
    chosen = a[f"parts_{selected.source}"]
    labels = part_labels(chosen, selected, graph)
    assert sorted(labels) == sorted(graph.node_ids)  # no part skipped on these frames
    ids = part_node_ids(chosen.parts, graph)
    for part, node_id in zip(chosen.parts, ids):  # the same part: the node's outline is the part's hull
        node = graph.node(node_id)
        hull = cv2.convexHull(np.asarray(part.polygon_px, np.float32)).reshape(-1, 2)
        assert cv2.contourArea(hull) == pytest.approx(node.area_px, rel=1e-3, abs=0.05)
        assert np.abs(hull.mean(axis=0) - np.asarray(node.polygon_px).mean(axis=0)).max() < 2.0
    result = json.loads((run.run_dir / "result.json").read_text())
    assert [n["id"] for n in result["nodes"]] == graph.node_ids  # result.json: the same ids
    assert result["grasp"]["node_id"] in labels
    # result.json names each chosen part's node, so its part indices (candidates, notes) can be read
    assert result["decomposition"]["part_node_ids"] == ids


def test_the_other_decompositions_parts_cannot_be_taken_for_nodes(run):
    a = run.artifacts
    graph, selected = a["graph"], a["parts"]
    others = [d for d in _decompositions(run).values() if d.source != selected.source]
    for d in others:
        labels = part_labels(d, selected, graph)
        assert labels == [f"{d.source.upper()} part {i}" for i in range(d.n_parts)]
        assert not set(labels) & set(graph.node_ids)
        title = decomposition_picture(a["observation"], d, selected, graph).title
        assert "NOT chosen" in title[1]
    title = decomposition_picture(a["observation"], a[f"parts_{selected.source}"], selected, graph).title
    assert "CHOSEN" in title[1]
    # before the selection (the decomposer's own picture) the parts are numbered, not named
    assert part_labels(a[f"parts_{selected.source}"], None, None)[0] == f"{selected.source.upper()} part 0"


def test_every_picture_is_titled_with_object_and_task_and_the_choice(run):
    obs, selected = run.artifacts["observation"], run.artifacts["parts"]
    for name, pic in _pictures(run).items():
        assert obs.object_name in pic.title[0] and obs.task in pic.title[0], name
        assert pic.top > 0
    for name in ("overlay.png", "shapes.png"):
        text = " ".join(_pictures(run)[name].title)
        assert f"chosen: {selected.source.upper()} decomposition" in text
        assert short_reason(selected.reason) in text


def test_the_in_points_are_drawn_in_every_picture(run):
    obs = run.artifacts["observation"]
    assert obs.in_points
    for name, pic in _pictures(run).items():
        img = _png(run, name)
        for uv in obs.in_points:
            x, y = pic.at(uv)
            assert tuple(int(c) for c in img[y, x]) == IN_POINT_COLOR, (name, uv)


def test_the_overlay_marks_the_contacts_and_the_parts_they_lie_on(run):
    a = run.artifacts
    obs, graph, grasp = a["observation"], a["graph"], a["grasp"]
    pic = overlay_picture(a)
    img = _png(run, "overlay.png")
    touched = contact_node_ids(obs, graph, grasp)
    assert grasp.node_id in touched  # the planned pads meet the grasped part's outline
    for uv in contact_pixels(obs, grasp):
        x, y = pic.at(uv)
        assert tuple(int(c) for c in img[y, x]) == CONTACT_COLOR
    cyan = np.all(img == np.array(CONTACT_COLOR), axis=2)
    for node_id in touched:  # the part's outline, dashed: cyan along a good share of it
        outline = np.asarray(graph.node(node_id).polygon_px)
        ring = np.vstack([outline, outline[:1]])
        samples = np.vstack([np.linspace(p, q, 20, endpoint=False) for p, q in zip(ring[:-1], ring[1:])])
        near = 0
        for uv in samples:
            x, y = pic.at(uv)
            near += bool(cyan[max(0, y - 2):y + 3, max(0, x - 2):x + 3].any())
        assert near / len(samples) > 0.25, node_id
    text = " ".join(pic.title)
    assert f"opening {grasp.width_m * 100:.1f} cm" in text and "approach" in text
    start, tip, angle = approach_arrow(obs, grasp)
    assert 0.0 <= angle <= 90.0 and np.isfinite(np.vstack([start, tip])).all()


@pytest.mark.parametrize("reason, words", [
    ("3D: 2 parts <= omega=10 and depth confidence 0.97 >= alpha=0.85; 3D has no more suspect parts than 2D "
     "(0 <= 0): layouts agree 0.98", "2 parts <= omega=10 and depth confidence 0.97 >= alpha=0.85"),
    ("2D: the paper's rule allows 3D (3D: 2 parts <= omega=10 and depth confidence 0.97 >= alpha=0.85) but "
     "3D has more suspect parts (1 > 0): layouts agree 0.40", "the paper's rule allows 3D but 3D has more suspect parts"),
    ("2D: 3D unavailable: too few valid points", "3D unavailable: too few valid points"),
    ("forced by selector.source=2d", "forced by selector.source=2d"),
])
def test_the_selectors_reason_in_a_few_words(reason, words):
    assert short_reason(reason) == words
