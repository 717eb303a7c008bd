"""Env runs that are CLI runs: body, sensor and ground changes (Env(changes=[...]) against
`neurohex run --change`), the course with the behaviour selector (gait="auto" against
`--gait auto`), and the info dict against summary.json (one field list)."""

import csv
import json
import subprocess

import numpy as np
import pytest

import neurohex

CHANGES = ["foot-gain:L1:0.5@4", "payload:1.2@2"]
CHANGE_STEPS = 400  # 14.8 s: both changes act, the gate sees strides before and after


@pytest.fixture(scope="module")
def weights(cli, tmp_path_factory):
    path = tmp_path_factory.mktemp("weights") / "w.json"
    subprocess.run([cli, "train", "--out", str(path), "--steps-per-gait", "300",
                    "--eval-steps", "50", "--transition-steps", "20"], check=True,
                   capture_output=True)
    return path


def cli_run(cli, out, *args):
    done = subprocess.run([cli, "run", *args, "--out", str(out)], capture_output=True, text=True)
    assert done.returncode in (0, 1), done.stderr  # 1: the run did not succeed
    with open(out / "series.csv", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    with open(out / "summary.json", encoding="utf-8") as f:
        summary = json.load(f)
    return rows, summary


def targets_of(rows):
    return np.array([[float(r[f"target.{j}"]) for j in neurohex.JOINT_NAMES] for r in rows])


def assert_info_is_summary(info, summary):
    for key in neurohex.SUMMARY_FIELDS:
        assert key in info and key in summary, key
        if isinstance(summary[key], float):
            assert info[key] == pytest.approx(summary[key], rel=1e-12, abs=1e-12), key
        else:
            assert info[key] == summary[key], key


def test_env_with_changes_equals_the_cli_run_with_them(cli, weights, tmp_path):
    rows, summary = cli_run(
        cli, tmp_path / "run", "--scenario", "flat", "--gait", "tetrapod", "--weights",
        str(weights), "--seed", "3", "--steps", str(CHANGE_STEPS), "--learn", "--gate",
        *[a for c in CHANGES for a in ("--change", c)])
    ctl = neurohex.Controller(gait="tetrapod", weights=str(weights), learning=True,
                              params={"gate": {"enabled": True}})
    env = neurohex.Env(scenario="flat", gait="tetrapod", seed=3, controller=ctl,
                       changes=CHANGES, max_episode_steps=CHANGE_STEPS)
    assert [c["spec"] for c in env.changes] == CHANGES
    assert env.changes == summary["changes"]
    env.reset()
    targets, pred, gate, info = [], [], [], None
    for _ in range(CHANGE_STEPS):
        _, _, terminated, truncated, info = env.step()
        targets.append(env.last_action)
        pred.append(ctl.telemetry["pred"][3])  # L1
        gate.append(ctl.telemetry["gate"][3])
    assert truncated and not terminated
    # series.csv rounds targets to 6 decimals and predictions to 5 significant digits
    np.testing.assert_allclose(targets, targets_of(rows), atol=6e-7, rtol=0)
    np.testing.assert_allclose(pred, [float(r["pred.L1"]) for r in rows], rtol=1e-4, atol=1e-5)
    np.testing.assert_array_equal(gate, [float(r["gate.L1"]) for r in rows])
    assert_info_is_summary(info, summary)
    # the changes act: the same run without them walks otherwise
    plain = neurohex.Env(scenario="flat", gait="tetrapod", seed=3, max_episode_steps=200,
                         controller=neurohex.Controller(gait="tetrapod", weights=str(weights)))
    plain.reset()
    for _ in range(200):
        plain.step()
    assert not np.array_equal(plain.last_action, targets[199])


def test_gate_state_in_the_telemetry(weights):
    ctl = neurohex.Controller(gait="tetrapod", weights=str(weights), learning=True,
                              params={"gate": {"enabled": True}})
    env = neurohex.Env(scenario="flat", gait="tetrapod", seed=1, controller=ctl,
                       changes=["foot-gain:L1:0.4@3"])
    env.reset()
    strides = []
    for _ in range(600):
        env.step()
        strides.append(ctl.telemetry["gate_strides_kept"].copy())
    t = ctl.telemetry
    assert t["gate_enabled"] is True
    for key in ("gate", "learned", "gate_openings", "gate_open_strides",
                "gate_mismatched_strides", "gate_fitting_strides", "gate_strides_kept",
                "gate_last_stride_rms", "gate_last_stride_nrmse"):
        assert t[key].shape == (6,), key
    assert (np.array(strides)[-1] > 0).all()  # every leg has finished strides
    assert np.isfinite(t["gate_last_stride_rms"]).all()
    # learning happens only through an open gate
    assert ((t["learned"] == 0) | (t["gate"] == 1)).all()
    off = neurohex.Controller(gait="tetrapod", seed=1)
    assert off.telemetry["gate_enabled"] is False
    assert np.isnan(off.telemetry["gate_last_stride_rms"]).all()  # no stride yet


def cli_error(cli, *args):
    done = subprocess.run([cli, "run", "--steps", "100", *args,
                           "--out", "/nonexistent/never"], capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    return done.stderr


@pytest.mark.parametrize("spec, scenario", [
    ("wobble:1", "flat"),               # unknown kind
    ("foot-gain:L4:0.5", "flat"),       # no such leg
    ("foot-gain:L1:3", "flat"),         # gain outside (0, 2]
    ("payload:9", "flat"),              # mass outside (0, 3]
    ("leg-short:R2:0.1", "flat"),       # scale outside [0.4, 1)
    ("slope:40", "flat"),               # angle outside [-15, 15]
    ("soft-ground:0", "flat"),          # stiffness outside [0.02, 1)
    ("slope:5", "gap"),                 # the scenario cannot take it
])
def test_bad_changes_give_the_cli_messages(cli, spec, scenario):
    with pytest.raises(ValueError) as raised:
        neurohex.Env(scenario=scenario, changes=[spec])
    message = str(raised.value)
    assert message.startswith("Env: changes"), message
    expected = cli_error(cli, "--scenario", scenario, "--change", spec)
    # the same parser, the same message after the place it names
    tail = message.split(spec, 1)[1]  # "': unknown leg 'L4'; valid: R1, ..."
    assert spec in expected and tail.strip() and tail in expected, (message, expected)


def test_changes_refused_as_a_whole():
    with pytest.raises(ValueError, match="foot-gain"):  # two of a kind on one leg
        neurohex.Env(changes=["foot-gain:L1:0.5", "foot-gain:L1:0.7@3"])
    with pytest.raises(ValueError, match="after the run's end"):
        neurohex.Env(changes=["foot-gain:L1:0.5@30"], max_episode_steps=100)
    neurohex.Env(changes=["foot-gain:L1:0.5@3"], max_episode_steps=100)  # 3 s < 3.7 s: fine
    with pytest.raises(ValueError, match="list of change specs"):
        neurohex.Env(changes="foot-gain:L1:0.5")
    with pytest.raises(ValueError, match=r"changes\[1\] must be a string"):
        neurohex.Env(changes=["foot-gain:L1:0.5", 3])


COURSE_STEPS = 2700  # 100 s: the selector's first change (caterpillar -> wave) is at 71 s
GAIT_CODES = {"wave": 0, "tetrapod": 1, "caterpillar": 2, "tripod": 3}  # series.csv "gait"


def test_course_with_auto_gait_equals_the_cli_run(cli, weights, tmp_path):
    rows, summary = cli_run(
        cli, tmp_path / "course", "--scenario", "course", "--course", "mixed", "--gait", "auto",
        "--weights", str(weights), "--seed", "1", "--steps", str(COURSE_STEPS))
    ctl = neurohex.Controller(gait="wave", weights=str(weights))  # any gait: auto starts cruising
    env = neurohex.make("AmosCourse-v0", course="mixed", gait="auto", controller=ctl, seed=1,
                        max_episode_steps=COURSE_STEPS)
    assert env.gait == "auto" and env.scenario == "course"
    for episode in range(2):  # a second episode starts again in the cruise gait
        env.reset(seed=1)
        targets, gaits, info = [], [], None
        for _ in range(COURSE_STEPS):
            _, _, terminated, truncated, info = env.step()
            targets.append(env.last_action)
            gaits.append(ctl.gait)
            if terminated or truncated:
                break
        assert len(targets) == len(rows)
        np.testing.assert_allclose(targets, targets_of(rows), atol=6e-7, rtol=0)
        assert [GAIT_CODES[g] for g in gaits] == [int(float(r["gait"])) for r in rows]
        assert_info_is_summary(info, summary)
    assert len(set(gaits)) > 1, "no gait change in the prefix: lengthen COURSE_STEPS"
    with pytest.raises(ValueError, match="gait=\"auto\" cannot be saved"):
        env.get_state()
    with pytest.raises(ValueError, match="needs the adaptive controller"):
        neurohex.Env(scenario="course", course="mixed", gait="auto", controller="cpg")


def test_info_and_summary_share_one_field_list():
    env = neurohex.make("AmosGap-v0", seed=1)
    _, info = env.reset()
    assert list(neurohex.SUMMARY_FIELDS)[:2] == ["steps", "sim_time_s"]
    assert set(neurohex.SUMMARY_FIELDS) <= set(info)
    assert info["time_s"] == info["sim_time_s"] and info["reached_at_s"] is None
