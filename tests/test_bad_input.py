"""Bad input anywhere in the CLI: exit 2, one line naming the file, key or value and the
fix, and no traceback. Each case runs ``pathfleet`` in-process on a real file."""

import gzip
from pathlib import Path

import pytest

from experiments.cli import main

ROOT = Path(__file__).resolve().parents[1]
NET = ROOT / "networks" / "data" / "spider.net.xml"
GAINS = "[agent]\nMp = 0.1\nts = 2.0\n"
VEHICLE = '<vehicle id="v0" depart="0"><route edges="B1B2 B2B3"/></vehicle>'


def routes(body: str) -> str:
    return f"<routes>{body}</routes>"


# (case id, experiment text, route file text or None, message the line must hold)
EXPERIMENTS = [
    (
        "fleet-agent-typo",
        "[fleet]\nagent = 20\n" + GAINS,
        None,
        "fleet.agent = 20: is not a known key; did you mean 'agents'?",
    ),
    ("routes-count-typo", "[routes]\ncont = 10\n" + GAINS, None, "did you mean 'count'?"),
    ("fleet-interaction-typo", "[fleet]\ninteraction = true\n" + GAINS, None, "did you mean 'interactions'?"),
    ("top-level-typo", "sed = 3\n" + GAINS, None, "sed = 3: is not a known key; did you mean 'seed'?"),
    (
        "grid-share-zero",
        GAINS + "[grid]\nagent_share = [0.5, 0.0]\n",
        None,
        "grid.agent_share[1] = 0.0: must be greater than 0",
    ),
    (
        "grid-share-over",
        GAINS + "[grid]\nagent_share = [1.5]\n",
        None,
        "grid.agent_share[0] = 1.5: must be less than or equal to 1",
    ),
    (
        "fleet-share-zero",
        "[fleet]\nagent_share = 0\n" + GAINS,
        None,
        "fleet.agent_share = 0: must be greater than 0",
    ),
    ("seed-fraction", "seed = 1.5\n" + GAINS, None, "seed = 1.5: must be a whole number"),
    ("fleet-scalar", "fleet = 20\n" + GAINS, None, "fleet = 20: must be a table ([fleet])"),
    ("agents-inf", "[fleet]\nagents = inf\n" + GAINS, None, "fleet.agents = inf: must be a whole number"),
    ("agents-nan", "[fleet]\nagents = nan\n" + GAINS, None, "fleet.agents = nan: must be a whole number"),
    (
        "agents-1e9",
        "[fleet]\nagents = 1_000_000_000\n" + GAINS,
        None,
        "fleet.agents = 1000000000: must be less than",
    ),
    (
        "routes-1e9",
        "[routes]\ncount = 1_000_000_000\n" + GAINS,
        None,
        "routes.count = 1000000000: must be less than",
    ),
    (
        "vmax-inf",
        "[agent]\nMp = 0.1\nts = 2.0\nvmax = inf\n",
        None,
        "agent.vmax = inf: must be a finite number",
    ),
    ("mp-without-ts", "[agent]\nMp = 0.1\n", None, "agent.Mp: give Mp and ts together"),
    ("no-gains", "[fleet]\nagents = 5\n", None, "agent: give gains"),
    ("mp-out-of-range", "[agent]\nMp = 1.5\nts = 2.0\n", None, "agent.Mp = 1.5: must be less than 1"),
    ("vehicle-typo", '[fleet]\nvehicle = "pasenger"\n' + GAINS, None, "fleet.vehicle = 'pasenger': must be"),
    ("planner-unknown", '[grid]\nplanner = ["fast"]\n' + GAINS, None, "grid.planner[0] = 'fast': must be"),
    ("grid-unsweepable", "[grid]\nspeed = [1.0]\n" + GAINS, None, "grid.speed = [1.0]: cannot be swept"),
    ("grid-negative", "[grid]\nvmax = [-1.0]\n" + GAINS, None, "grid.vmax[0] = -1.0: must be greater than 0"),
    ("grid-empty", "[grid]\nvmax = []\n" + GAINS, None, "grid.vmax = []: must have at least 1 item"),
    (
        "grade-unknown",
        '[grid]\nlocalization = ["rtk2"]\n' + GAINS,
        None,
        "grid.localization[0] = 'rtk2': must be",
    ),
    (
        "speed-scale-above-1",
        "[grid]\nspeed_scale = [0.5, 1.5]\n" + GAINS,
        None,
        "grid.speed_scale[1] = 1.5: must be less than or equal to 1",
    ),
    (
        "speed-scale-zero",
        "[agent]\nMp = 0.1\nts = 2.0\nspeed_scale = 0\n",
        None,
        "agent.speed_scale = 0: must be greater than 0",
    ),
    (
        "design-half",
        "[grid]\ndesign = [{ Mp = 0.1 }]\n",
        None,
        "grid.design[0] = {'Mp': 0.1}: give Mp and ts together",
    ),
    ("design-typo", "[grid]\ndesign = [{ Mp = 0.1, tss = 2.0 }]\n", None, "did you mean 'ts'?"),
    (
        "bound-zero",
        "[report]\nbounds = [0.0, 0.5]\n" + GAINS,
        None,
        "report.bounds[0] = 0.0: must be greater than 0",
    ),
    (
        "quantile-one",
        "[report]\nquantile = 1.0\n" + GAINS,
        None,
        "report.quantile = 1.0: must be less than 1",
    ),
    ("dt-zero", "dt = 0\n" + GAINS, None, "dt = 0: must be greater than 0"),
    ("geometry-unknown", 'geometry = "g3"\n' + GAINS, None, "geometry = 'g3': must be"),
    (
        "routes-both",
        '[routes]\ncount = 5\nfile = "r.rou.xml"\n' + GAINS,
        routes(VEHICLE),
        "give a count (random routes) or a file, not both",
    ),
    (
        "on-error-unknown",
        '[routes]\nfile = "r.rou.xml"\non_error = "ignore"\n' + GAINS,
        routes(VEHICLE),
        "routes.on_error = 'ignore': must be 'skip' or 'fail'",
    ),
    ("not-toml", "[agent\nMp = 0.1\n", None, "not valid TOML"),
    # route files
    (
        "route-file-missing",
        '[routes]\nfile = "nope.rou.xml"\n' + GAINS,
        None,
        "routes.file = 'nope.rou.xml': no such file",
    ),
    ("route-file-empty", '[routes]\nfile = "r.rou.xml"\n' + GAINS, "", "not a readable SUMO route file"),
    (
        "route-file-malformed",
        '[routes]\nfile = "r.rou.xml"\n' + GAINS,
        "<routes><vehicle id=",
        "not a readable SUMO route file",
    ),
    ("route-file-nothing", '[routes]\nfile = "r.rou.xml"\n' + GAINS, routes(""), "nothing to drive"),
    (
        "route-unknown-edge",
        '[routes]\nfile = "r.rou.xml"\n' + GAINS,
        routes('<route id="r1" edges="B1B2 ZZ9"/><vehicle id="v" route="r1" depart="0"/>'),
        "route 'r1' names edge 'ZZ9', which is not in spider.net.xml",
    ),
    (
        "trip-unknown-edge",
        '[routes]\nfile = "r.rou.xml"\n' + GAINS,
        routes('<trip id="t" from="B1B2" to="nope" depart="0"/>'),
        "trip 't' names edge 'nope'",
    ),
    (
        "route-ref-undefined",
        '[routes]\nfile = "r.rou.xml"\n' + GAINS,
        routes('<vehicle id="v" route="r9" depart="0"/>'),
        "'v' uses route 'r9', which the file does not define",
    ),
    (
        "vtype-undefined",
        '[routes]\nfile = "r.rou.xml"\n' + GAINS,
        routes('<vehicle id="v" type="bus" depart="0"><route edges="B1B2"/></vehicle>'),
        "'v' has type 'bus', which no file before it defines; define the vType",
    ),
    (
        "vtype-distribution-zero",
        '[routes]\nfile = "r.rou.xml"\n' + GAINS,
        routes(
            '<vType id="a"/><vType id="b"/><vTypeDistribution id="mix" vTypes="a b" probabilities="0 0"/>'
            '<vehicle id="v" type="mix" depart="0"><route edges="B1B2"/></vehicle>'
        ),
        "vTypeDistribution 'mix': probabilities 0 0 for 2 vTypes; give one non-negative probability",
    ),
    (
        "vtype-distribution-unknown-member",
        '[routes]\nfile = "r.rou.xml"\n' + GAINS,
        routes('<vTypeDistribution id="mix" vTypes="a"/>'),
        "vTypeDistribution 'mix' names vType 'a', which no file before it defines",
    ),
    (
        "vclass-unknown",
        '[routes]\nfile = "r.rou.xml"\n' + GAINS,
        routes('<vType id="hover" vClass="hovercraft"/>'),
        "vType 'hover' has vClass 'hovercraft', which SUMO does not know; use one of",
    ),
    (
        "trip-unroutable-fail",
        '[routes]\nfile = "r.rou.xml"\non_error = "fail"\n' + GAINS,
        routes('<trip id="t" from="B1B2" to="B1B2x" depart="0"/>'),
        "trip 't'",
    ),
    (
        "flow-without-rate",
        '[routes]\nfile = "r.rou.xml"\n' + GAINS,
        routes('<flow id="f" begin="0" end="10"><route edges="B1B2"/></flow>'),
        "flow 'f': give period, number, vehsPerHour or probability",
    ),
    # networks named by an experiment
    ("net-missing", "", None, "network = 'nope.net.xml': no such file"),
    ("net-not-xml", "", None, "malformed XML at line 1"),
    ("net-not-sumo", "", None, "not a SUMO network: an element lacks the attribute 'convBoundary'"),
]


@pytest.mark.parametrize("case, text, route_text, message", EXPERIMENTS, ids=[c[0] for c in EXPERIMENTS])
def test_bad_experiment_inputs(tmp_path, capsys, case, text, route_text, message):
    network = NET
    if case == "net-missing":
        network = "nope.net.xml"
    elif case == "net-not-xml":
        network = tmp_path / "broken.net.xml"
        network.write_text("not xml at all")
    elif case == "net-not-sumo":
        network = tmp_path / "other.net.xml"
        network.write_text('<net version="1.9"><location netOffset="0,0"/></net>')
    if route_text is not None:
        (tmp_path / "r.rou.xml").write_text(route_text)
    file = tmp_path / "e.toml"
    file.write_text(f'network = "{network}"\n{text or GAINS}')
    err = _fails(capsys, ["run", str(file), "--out", str(tmp_path / "out"), "--quiet"])
    assert message in err
    assert str(file) in err or case in ("not-toml",)
    assert not (tmp_path / "out" / "runs").exists()  # nothing ran


CLI = [
    ("routes-zero", ["net", "inspect", str(NET), "--routes", "0"], "argument --routes: 0 is out of range"),
    ("routes-word", ["net", "inspect", str(NET), "--routes", "ten"], "'ten' is not a whole number"),
    ("seed-negative", ["net", "inspect", str(NET), "--seed", "-1"], "argument --seed: -1 is out of range"),
    (
        "min-radius-negative",
        ["net", "inspect", str(NET), "--min-radius", "-2"],
        "out of range; give a number in (0",
    ),
    ("geometry-choice", ["net", "inspect", str(NET), "--geometry", "g3"], "invalid choice: 'g3'"),
    (
        "workers-zero",
        ["run", "tests/data/small.toml", "--workers", "0"],
        "argument --workers: 0 is out of range",
    ),
    ("dask-local-zero", ["run", "tests/data/small.toml", "--dask-local", "0"], "argument --dask-local"),
    (
        "time-scale-negative",
        ["drive", "--hil", "--time-scale", "-1"],
        "argument --time-scale: -1.0 is out of range",
    ),
    (
        "time-scale-zero",
        ["drive", "--hil", "--time-scale", "0"],
        "argument --time-scale: 0.0 is out of range",
    ),
    ("max-time-nan", ["drive", "--hil", "--max-time", "nan"], "argument --max-time: nan is out of range"),
    ("bounds-zero", ["report", ".", "--bounds", "0.5", "0"], "argument --bounds: 0.0 is out of range"),
    ("report-quantile", ["report", ".", "--quantile", "1.5"], "argument --quantile: 1.5 is out of range"),
    (
        "report-overlaps",
        ["report", ".", "--max-overlaps", "-1"],
        "argument --max-overlaps: -1.0 is out of range",
    ),
    ("report-two-no-out", ["report", "results/tradeoff", "results/thesis"], "2 folders: give --out DIR"),
    (
        "tune-overlaps",
        ["tune", "tests/data/small.toml", "--bound", "0.2", "--max-overlaps", "-0.5"],
        "argument --max-overlaps: -0.5 is out of range",
    ),
    ("tune-no-bound", ["tune", "tests/data/small.toml"], "the following arguments are required: --bound"),
    (
        "tune-bound-negative",
        ["tune", "tests/data/small.toml", "--bound", "-0.2"],
        "argument --bound: -0.2 is out of range",
    ),
    (
        "tune-quantile-zero",
        ["tune", "tests/data/small.toml", "--bound", "0.2", "--quantile", "0"],
        "argument --quantile: 0.0 is out of range",
    ),
    (
        "tune-tolerance",
        ["tune", "tests/data/small.toml", "--bound", "0.2", "--tolerance", "2"],
        "argument --tolerance: 2.0 is out of range",
    ),
    ("unknown-command", ["fly"], "invalid choice: 'fly'"),
    ("unknown-flag", ["thesis", "--fast"], "unrecognized arguments: --fast"),
    ("experiment-missing", ["run", "nope.toml"], "nope.toml: no such experiment file"),
    ("net-missing", ["net", "inspect", "nope.net.xml"], "nope.net.xml: no such network file"),
    ("drive-nothing", ["drive"], "give a drive CONFIG.toml, or --hil"),
    ("drive-config-missing", ["drive", "nope.toml", "--hil"], "nope.toml: no such drive config"),
]


@pytest.mark.parametrize("case, argv, message", CLI, ids=[c[0] for c in CLI])
def test_bad_cli_flags(capsys, monkeypatch, case, argv, message):
    monkeypatch.chdir(ROOT)
    assert message in _fails(capsys, argv)


def test_net_inspect_on_a_corrupt_gzip_network(tmp_path, capsys):
    bad = tmp_path / "town.net.xml.gz"
    bad.write_bytes(gzip.compress(b"<net>")[:-8])
    assert "town.net.xml.gz: not a readable SUMO network" in _fails(capsys, ["net", "inspect", str(bad)])


def test_report_on_a_folder_without_runs_says_so_and_exits_1(tmp_path, capsys):
    assert main(["report", str(tmp_path)]) == 1
    out, err = capsys.readouterr()
    assert (
        err.strip().splitlines()
        == [f"pathfleet: {tmp_path}: no run results (runs/*.parquet); run `pathfleet run` first"]
        and not out
    )


DRIVES = [
    ("gyro-unknown", 'gyro = "imus"', "gyro = 'imus': must be '' or 'imu'"),
    ("key-typo", "vmaxx = 3", "vmaxx = 3: is not a known key; did you mean 'vmax'?"),
    ("datum-latitude", "datum = [95.0, 0.0, 0.0]", "datum[0] = 95.0: must be less than or equal to 90"),
    ("datum-short", "datum = [1.0, 2.0]", "datum[2]: is required"),
    ("datum-word", 'datum = "MIT"', "datum = 'MIT'"),
    (
        "piece-negative",
        "[path]\npieces = [[-1.0, 0.0]]",
        "path.pieces = [[-1.0, 0.0]]: segment 0: length -1.0 m is not positive",
    ),
    ("pieces-empty", "[path]\npieces = []", "path.pieces = []: must have at least 1 item"),
    ("piece-short", "[path]\npieces = [[1.0]]", "path.pieces[0] = [1.0]: must have at least 2 items"),
    (
        "steering-typo",
        "[steering]\ncenter = 1500",
        "steering.center = 1500: is not a known key; did you mean 'center_us'?",
    ),
    ("steering-order", "[steering]\nmin_us = 1600", "needs min_us < center_us + trim_us < max_us"),
    ("esc-order", "[esc]\nmax_us = 1400", "needs neutral_us < max_us"),
    ("dt-string", 'dt = "0.05"', "dt = '0.05': must be a number"),
    ("vmax-nan", "vmax = nan", "vmax = nan: must be a finite number"),
    ("baud-fraction", "gps_baud = 9600.5", "gps_baud = 9600.5: must be a whole number"),
    ("steering-scalar", "steering = 3", "steering = 3: must be a table ([steering])"),
    ("vehicle-typo", 'vehicle = "rc10"', "vehicle = 'rc10': must be 'rc10t3', 'passenger', 'bus', 'truck'"),
    ("backend-unknown", 'servo_backend = "arduino"', "servo_backend = 'arduino': must be"),
    ("not-toml", "vmax = ", "not valid TOML"),
    ("old-and-new-name", "overshoot = 0.1\nMp = 0.2", "overshoot and Mp are the same setting; keep Mp only"),
]


@pytest.mark.parametrize("case, text, message", DRIVES, ids=[c[0] for c in DRIVES])
def test_bad_drive_configs_stop_before_any_port_opens(tmp_path, capsys, case, text, message):
    file = tmp_path / "truck.toml"
    file.write_text(text + "\n")
    err = _fails(capsys, ["drive", str(file), "--hil", "--max-time", "1"])
    assert message in err and str(file) in err


def test_the_table_has_at_least_40_cases():
    assert len(EXPERIMENTS) + len(CLI) + 2 + len(DRIVES) >= 40


def _fails(capsys, argv) -> str:
    """Run ``pathfleet argv``: it must exit 2 with one line on stderr and no traceback."""
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's usage errors
        code = exc.code
    out, err = capsys.readouterr()
    assert code == 2, (out, err)
    assert "Traceback" not in out + err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("pathfleet: error: ")
    return lines[0]


def test_the_shipped_drive_example_is_valid():
    from math import pi

    from fleet.hardware.config import load_config

    config = load_config(ROOT / "experiments" / "drive_example.toml")
    assert abs(config.path.length - (20.0 + pi)) < 1e-9 and config.vehicle.name == "rc10t3"


def test_a_drive_configs_old_gain_keys_still_read_with_a_deprecation_line(tmp_path):
    """``overshoot`` and ``settling_s`` are ``Mp`` and ``ts`` now (one name per concept,
    as in the experiments); a config that still says them gives the same gains."""
    from fleet.hardware.config import load_config

    old, new = tmp_path / "old.toml", tmp_path / "new.toml"
    old.write_text("overshoot = 0.2\nsettling_s = 1.5\n")
    new.write_text("Mp = 0.2\nts = 1.5\n")
    with pytest.warns(FutureWarning) as caught:
        read = load_config(old)
    lines = sorted(str(w.message).split(": ", 1)[1] for w in caught)
    assert lines == ["overshoot is deprecated; write Mp = 0.2", "settling_s is deprecated; write ts = 1.5"]
    assert (read.Mp, read.ts) == (0.2, 1.5) == (load_config(new).Mp, load_config(new).ts)


SCENARIO_NET = ROOT / "networks" / "data" / "grid.net.xml"
SUMOCFG = (
    '<configuration><input><net-file value="{net}"/><route-files value="{routes}"/></input>'
    '<time><begin value="0"/><end value="60"/></time></configuration>'
)
GRID_ROUTE = '<vehicle id="v0" depart="0"><route edges="A0A1 A1A2"/></vehicle>'

# (case id, experiment text with {cfg} for the .sumocfg's path, .sumocfg text or None, route file text,
#  message the line must hold)
SCENARIOS = [
    ("scenario-and-network", f'network = "{SCENARIO_NET}"\nscenario = "{{cfg}}"\n', "ok", GRID_ROUTE,
     "scenario and network: give one"),
    ("scenario-missing", 'scenario = "nope.sumocfg"\n', None, GRID_ROUTE, "no such SUMO configuration"),
    ("scenario-malformed", 'scenario = "{cfg}"\n', "this is not xml", GRID_ROUTE, "malformed XML"),
    ("scenario-names-a-missing-file", 'scenario = "{cfg}"\n', "missing-routes", GRID_ROUTE, "nope.rou.xml"),
    ("agent-share-above-1", 'scenario = "{cfg}"\n[fleet]\nagent_share = 1.5\n', "ok", GRID_ROUTE,
     "fleet.agent_share = 1.5: must be less than or equal to 1"),
    ("scenario-without-traffic", 'scenario = "{cfg}"\n[fleet]\ninteractions = false\n', "ok", GRID_ROUTE,
     "a scenario is SUMO's traffic"),
    ("scenario-unknown-edge", 'scenario = "{cfg}"\n', "ok",
     '<vehicle id="v0" depart="0"><route edges="A0A1 nowhere"/></vehicle>', "'nowhere'"),
    ("scenario-bad-vtype", 'scenario = "{cfg}"\n', "ok",
     '<vType id="slow" accel="fast"/><vehicle id="v0" type="slow" depart="0"><route edges="A0A1"/></vehicle>',
     "Invalid Car-Following-Model Attribute accel"),
]  # fmt: skip


SCENARIO_IDS = [c[0] for c in SCENARIOS]


@pytest.mark.parametrize("case, text, cfg_text, route_text, message", SCENARIOS, ids=SCENARIO_IDS)
def test_bad_scenario_inputs(tmp_path, capsys, case, text, cfg_text, route_text, message):
    cfg = tmp_path / "s.sumocfg"
    (tmp_path / "r.rou.xml").write_text(routes(route_text))
    if cfg_text == "ok":
        cfg.write_text(SUMOCFG.format(net=SCENARIO_NET, routes="r.rou.xml"))
    elif cfg_text == "missing-routes":
        cfg.write_text(SUMOCFG.format(net=SCENARIO_NET, routes="nope.rou.xml"))
    elif cfg_text is not None:
        cfg.write_text(cfg_text)
    file = tmp_path / "e.toml"
    file.write_text(text.format(cfg=cfg) + "[agent]\nMp = 0.1\nts = 2.0\n")
    err = _fails(capsys, ["run", str(file), "--out", str(tmp_path / "out"), "--quiet"])
    assert message in err
    assert not (tmp_path / "out" / "runs").exists()  # nothing ran
