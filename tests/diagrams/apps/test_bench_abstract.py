"""The abstract layer's bench times new inputs: every repeat a record with one object moved a little."""

import math

from diagrams.apps.bench_abstract import bench_abstract_layer, bench_record, nudged
from systems.translator import abstract_state_of


def test_every_repeat_has_a_record_of_its_own():
    base = bench_record()
    records = [nudged(base, r) for r in range(200)]
    poses = [tuple((o.pose.x, o.pose.y) for o in record.objects) for record in records]
    assert len(set(poses)) == len(poses)
    for record in records:
        moved = [(a, b) for a, b in zip(base.objects, record.objects, strict=True) if a.pose != b.pose]
        assert len(moved) == 1
        (before, after), = moved
        assert before.kind != "tube"
        assert 0.0005 < math.dist((before.pose.x, before.pose.y), (after.pose.x, after.pose.y)) < 0.005


def test_a_few_millimetres_keep_the_scene_s_literals():
    assert abstract_state_of("tube", nudged(bench_record(), 7)) == abstract_state_of("tube", bench_record())


def test_the_bench_reports_each_figure():
    figures = bench_abstract_layer(repeats=3)
    assert figures["literals"] == len(abstract_state_of("tube", bench_record()))
    for name in ("translator_update", "plan", "primitive_goal"):
        assert figures[name]["repeats"] == 3 and figures[name]["median_us"] > 0
