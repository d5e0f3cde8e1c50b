"""The sweep spec loader (scripts/sweeplib/spec.py): the tasks a spec expands to, and its errors,
which name the file and the field."""
import glob
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from sweeplib.spec import SpecError, load_spec  # noqa: E402

SCENARIO = os.path.join(ROOT, "experiments", "trot_in_place.yaml")


def spec(tmp_path, text, **kw):
    path = tmp_path / "spec.yaml"
    path.write_text(f"scenario: {SCENARIO}\n" + text)
    return load_spec(str(path), **kw)


def error(tmp_path, text):
    with pytest.raises(SpecError) as e:
        spec(tmp_path, text)
    return str(e.value)


def test_a_grid_expands_to_every_combination_and_seed(tmp_path):
    s = spec(tmp_path, "name: g\nseeds: [1, 2]\nset: [duration_s=3]\n"
             "grid:\n  load.front_leg_mass_scale: [1, 2]\n  attitude_pi.enabled: [false, true]\n")
    assert len(s.tasks) == 2 * 2 * 2
    t = s.tasks[-1]
    assert t.point == "front_leg_mass_scale=2_enabled=true" and t.seed == 2
    assert t.dir == "front_leg_mass_scale=2_enabled=true/seed_2"
    # the spec's overrides first, then the grid's
    assert t.overrides == ["duration_s=3", "load.front_leg_mass_scale=2", "attitude_pi.enabled=true"]
    assert s.axes == ["load.front_leg_mass_scale", "attitude_pi.enabled"]


def test_seeds_from_the_command_line_replace_the_specs(tmp_path):
    s = spec(tmp_path, "name: g\nseeds: [1, 2]\npoints:\n  - {name: a}\n  - {name: b, seeds: [2, 7]}\n", seeds=3)
    assert [(t.point, t.seed) for t in s.tasks] == [("a", 1), ("a", 2), ("a", 3), ("b", 2)]


def test_a_point_that_names_another_runs_in_a_later_stage_with_its_folder(tmp_path):
    s = spec(tmp_path, "name: r\npoints:\n  - {name: test, set: ['motor_map.load_file={point:learn}/map.bin']}\n"
             "  - {name: learn}\n")
    learn, test = s.tasks
    assert (learn.point, learn.stage) == ("learn", 0)
    assert (test.point, test.stage) == ("test", 1)
    assert test.overrides == ["motor_map.load_file={out}/learn/seed_1/map.bin"]


def test_a_point_may_keep_a_subset_of_the_grid_and_name_a_combination(tmp_path):
    s = spec(tmp_path, "name: r\ngrid:\n  gait: {trot: [locomotion.gait=trot], pace: [locomotion.gait=pace]}\n"
             "points:\n  - {name: learn}\n  - {name: test, grid: false, "
             "set: ['motor_map.load_file={point:learn@gait=pace}/map.bin']}\n")
    assert [t.point for t in s.tasks] == ["learn_trot", "learn_pace", "test"]
    assert s.tasks[-1].overrides == ["motor_map.load_file={out}/learn_pace/seed_1/map.bin"]


@pytest.mark.parametrize("text, says", [
    ("name: x\nbogus: 1\n", "field 'bogus'"),
    ("name: x\npoints:\n  - {name: a, set: ['x={point:a}']}\n", "reference each other in a cycle: a -> a"),
    ("name: x\npoints:\n  - {name: a}\n  - {name: a}\n", "field 'points' names 'a' twice"),
    ("name: x\npoints:\n  - {name: a, set: ['x={point:b}']}\n", "refers to {point:b}, which is no point"),
    ("name: x\npoints:\n  - {name: a, scenario: nowhere.yaml}\n", "field 'points[0].scenario' names"),
    ("name: x\nlayout: 'p/{seed}'\n", "field 'layout' must be a folder pattern holding {point} and {seed}"),
    ("name: x\ngrid: {a.b: []}\n", "field 'grid.a.b' must be a non-empty list"),
    ("name: x\ntable: steady.mean_pitch_deg\n", "field 'table' must be a list"),
    ("name: x\npoints: [{name: a}]\ntables: [{name: t, rows: [{label: r, point: b}], columns: [{head: h, value: label}]}]\n",
     "field 'tables[0].rows[0].point' is 'b', which is no point of the spec"),
    ("name: x\npoints: [{name: a}]\ntables: [{name: t, rows: [{label: r, point: a}], columns: [{head: h, value: mean}]}]\n",
     "field 'tables[0].columns[0].value' is 'mean', allowed: label, across"),
    ("name: x\npoints: [{name: a}]\ntables: [{name: t, across: {axis: seed, head: s, labels: {1: one}}, "
     "rows: [{label: r, point: a}], columns: [{head: h, value: label}]}]\n",
     "field 'tables[0].across.axis' is 'seed', allowed: no axes"),
])
def test_a_bad_spec_names_the_file_and_the_field(tmp_path, text, says):
    message = error(tmp_path, text)
    assert str(tmp_path / "spec.yaml") in message
    assert says in message, message


def test_every_shipped_spec_loads():
    specs = glob.glob(os.path.join(ROOT, "experiments", "sweeps", "**", "*.yaml"), recursive=True)
    assert len(specs) >= 10
    for path in specs:
        s = load_spec(path)
        assert s.tasks, path
        assert len({t.dir for t in s.tasks}) == len(s.tasks), path
