"""``cps-lirl compare --backend ray``: the cells as Ray tasks on a local instance give the same ``results.csv``
as ``--jobs 1``; a rerun skips the finished cells (Ray is not even started); a cell run on a node without the
experiment folder comes back whole (its files written on the driver, superseded checkpoints left out); a
failing task is one line naming the cell; bad backend / address values are one-line ``ConfigError`` s; and
no Ray process outlives the run."""

from __future__ import annotations

import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

import pytest

ray = pytest.importorskip("ray", reason="ray is not installed (pip install 'cps-lirl[ray]')")

import cps_lirl  # noqa: E402
from cps_lirl import __version__, cli  # noqa: E402
from cps_lirl.errors import ConfigError, UserError  # noqa: E402
from cps_lirl.experiments import compare, presets, ray_backend  # noqa: E402
from cps_lirl.experiments.compare import CompareConfig, MethodConfig, load_toml, validate  # noqa: E402
from cps_lirl.experiments.run import evaluate  # noqa: E402

#: two policies and a 1-episode learner on assembly/J10R3 cut to 10 decisions, two seeds (6 cells)
ARGS = ["compare", "--methods", "random,zero-latent,lirl-ddpg", "--scenarios", "assembly/J10R3", "--seeds", "2",
        "--episodes", "1", "--eval-episodes", "1", "--env-opt", "max_steps=10", "--no-reference", "--no-progress"]


def _ray_processes(temp: Path) -> list[str]:
    """Processes whose command line names Ray's temp dir ``temp`` (raylet, GCS, workers, agents)."""
    found = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                cmd = (d / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            except OSError:
                continue
            if str(temp) in cmd:
                found.append(f"{d.name}: {cmd[:120]}")
    return found


@pytest.fixture(scope="module")
def ray_temp(tmp_path_factory):
    """Ray's temp dir under the test's tmp dir where the path is short (unix sockets: ~107 characters)."""
    temp = tmp_path_factory.mktemp("r")
    own = len(str(temp)) > 40
    if own:
        temp = Path(tempfile.mkdtemp(prefix="r", dir="/tmp"))
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("RAY_TMPDIR", str(temp))
        mp.setenv("RAY_DISABLE_USAGE_STATS", "1")
        yield temp
    if ray.is_initialized():
        ray.shutdown()
    if own:
        shutil.rmtree(temp, ignore_errors=True)


@pytest.fixture(scope="module")
def runs(tmp_path_factory, ray_temp) -> tuple[Path, Path]:
    base = tmp_path_factory.mktemp("cmp")
    local, on_ray = base / "local", base / "ray"
    assert cli.main(ARGS + ["--jobs", "1", "--out", str(local)]) == 0
    assert cli.main(ARGS + ["--backend", "ray", "--jobs", "2", "--out", str(on_ray)]) == 0
    return local, on_ray


def test_ray_results_equal_the_local_ones(runs, ray_temp):
    local, on_ray = runs
    assert (on_ray / "results.csv").read_text() == (local / "results.csv").read_text()
    names = sorted(p.name for p in (local / "cells").glob("*.json"))
    assert len(names) == 6 and names == sorted(p.name for p in (on_ray / "cells").glob("*.json"))
    for n in names:
        a, b = (json.loads((d / "cells" / n).read_text()) for d in (local, on_ray))
        assert (a["train"], a["eval"], a["identity"]) == (b["train"], b["eval"], b["identity"])
    assert not (on_ray / ray_backend.TOKEN_FILE).exists()
    assert not ray.is_initialized()  # the backend shut down the instance it started
    deadline = time.monotonic() + 20
    while _ray_processes(ray_temp) and time.monotonic() < deadline:
        time.sleep(0.5)
    assert _ray_processes(ray_temp) == []


def test_a_rerun_on_ray_skips_the_finished_cells(runs, ray_temp, caplog):
    _, on_ray = runs
    before = {p: p.stat().st_mtime_ns for p in (on_ray / "cells").glob("*.json")}
    sessions = set((ray_temp / "ray").glob("session_2*"))
    caplog.set_level("INFO")
    assert cli.main(ARGS + ["--backend", "ray", "--jobs", "2", "--out", str(on_ray)]) == 0
    assert "6 cells, 6 done, 0 to run" in caplog.text
    assert {p: p.stat().st_mtime_ns for p in (on_ray / "cells").glob("*.json")} == before
    assert set((ray_temp / "ray").glob("session_2*")) == sessions  # nothing to run: Ray not started


def test_a_cell_without_the_shared_folder_comes_back_whole(tmp_path, one_thread):
    """``_task`` as a node without the driver's folder runs it: the files travel in the result."""
    node_tmp = set(Path(tempfile.gettempdir()).glob("cps-lirl-cell-*"))
    cfg = CompareConfig([MethodConfig("lirl-ddpg", 2)], ["assembly/J10R3"], seeds=1, eval_episodes=1,
                        env_options={"*": {"max_steps": 10}}, checkpoint_every=1, references=False)
    validate(cfg)
    cell = ("lirl-ddpg", "assembly/J10R3", None, None, 0)
    name = compare.cell_name(*cell)
    driver = tmp_path / "driver"
    driver.mkdir()
    ray_backend.atomic_write_text(driver / ray_backend.TOKEN_FILE, "the driver's token\n")
    grid_cell = next(c for c in compare.grid_cells(cfg, quiet=True) if c.name == name)
    res = ray_backend._task(presets._cell_in_child, ("compare", str(driver), cfg.to_dict()), 1, "another token",
                            __version__, name, tuple(grid_cell))
    assert not res.shared
    assert sorted(driver.iterdir()) == [driver / ray_backend.TOKEN_FILE]  # the task wrote nothing there
    assert set(Path(tempfile.gettempdir()).glob("cps-lirl-cell-*")) == node_tmp  # its temporary folder is gone
    rels = list(res.files)
    assert rels[-1] == f"cells/{name}.json"
    ckpts = sorted(r for r in rels if "/checkpoints/" in r)
    assert [Path(r).name for r in ckpts] == ["ep000002.pt", "latest.json"]  # ep000001.pt superseded
    written = ray_backend.write_missing(driver, res.files)
    assert len(written) == len(rels)
    assert ray_backend.write_missing(driver, res.files) == []  # what the driver has is not rewritten
    row = json.loads((driver / "cells" / f"{name}.json").read_text())
    assert row == json.loads(json.dumps(res.row))
    run_dir = driver / row["run"]
    assert {"config.json", "episodes.csv", "final.pt"} <= {p.name for p in run_dir.iterdir()}
    assert (driver / "exports" / name).is_dir() == ("export" in row)
    again = evaluate(str(run_dir), episodes=1, seed=row["eval_seed"])  # the copied run is a usable run directory
    assert again.summary()["mean"]["objective"] == pytest.approx(row["eval"]["objective"], rel=1e-12)


def test_a_failing_task_is_one_line_naming_the_cell(tmp_path, ray_temp, monkeypatch):
    ray.init(num_cpus=1, include_dashboard=False)
    try:
        out = tmp_path / "out"
        with pytest.raises(UserError) as e:
            ray_backend.run_cells_ray([("not-a-number",)], 1, int, (str(out),), lambda row: None, out=out,
                                      name=lambda x: f"cell-{x}")
        msg = str(e.value)
        assert "cell cell-not-a-number failed on a Ray worker: TypeError" in msg and "\n" not in msg
        assert ray.is_initialized()  # the caller's instance is left running
        with monkeypatch.context() as m:  # a node with another cps-lirl than the driver's refuses the cell
            m.setattr(cps_lirl, "__version__", "0.0.0-driver")
            with pytest.raises(UserError) as e:
                ray_backend.run_cells_ray([("1",)], 1, int, (str(out),), lambda row: None, out=out,
                                          name=lambda x: f"cell-{x}")
        msg = str(e.value)
        assert msg.startswith("cell cell-1: node ") and f"has cps-lirl {__version__}, the driver 0.0.0-driver" in msg
        assert "\n" not in msg
    finally:
        ray.shutdown()


@pytest.mark.parametrize("kw, field, allowed", [
    ({"backend": "slurm"}, "backend", "local, ray"),
    ({"backend": "ray", "address": "localhost"}, "address", "auto, HOST:PORT, ray://HOST:PORT"),
    ({"backend": "ray", "address": "head:99999"}, "address", "auto, HOST:PORT"),
    ({"address": "auto"}, "address", "an address only with backend 'ray'"),
])
def test_bad_backend_or_address_is_a_config_error(kw, field, allowed):
    cfg = CompareConfig([MethodConfig("random")], ["assembly/J10R3"], **kw)
    with pytest.raises(ConfigError) as e:
        validate(cfg)
    assert e.value.field == field and allowed in str(e.value) and "\n" not in str(e.value)


def test_good_addresses_and_toml_keys(tmp_path):
    for address in ("auto", "10.0.0.1:6379", "head-node.cluster:6379", "ray://head:10001", None):
        validate(CompareConfig([MethodConfig("random")], ["assembly/J10R3"], backend="ray", address=address))
    f = tmp_path / "c.toml"
    f.write_text('scenarios = ["assembly/J10R3"]\nbackend = "ray"\naddress = "auto"\n[methods.random]\n')
    kw = load_toml(f)
    assert (kw["backend"], kw["address"]) == ("ray", "auto")


def test_cli_bad_backend_is_one_line_exit_2_and_nothing_written(tmp_path, capsys):
    out = tmp_path / "out"
    assert cli.main(ARGS + ["--backend", "dask", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "'backend'" in err and "local, ray" in err
    assert not out.exists()


def test_without_ray_the_error_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    with pytest.raises(UserError, match=r"pip install 'cps-lirl\[ray\]'"):
        validate(CompareConfig([MethodConfig("random")], ["assembly/J10R3"], backend="ray"))
    with pytest.raises(UserError, match=r"pip install 'cps-lirl\[ray\]'"):
        ray_backend.import_ray()
