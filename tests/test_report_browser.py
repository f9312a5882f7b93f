"""The comparison report as a person opens it: a tiny real comparison, its ``report.html`` loaded in headless
Chromium (selenium), a screenshot that is not blank, no console error, every image decoded, every table with
rows, nothing fetched from the network; and the report's parts on hand-made inputs (env-step curves, the
missing cells, the best cell of each method)."""

from __future__ import annotations

import base64
import importlib.util
import json
import re
from pathlib import Path

import numpy as np
import pytest

from cps_lirl import cli
from cps_lirl.experiments import compare, report
from cps_lirl.experiments.compare import load_cells

CHROMIUM, DRIVER = Path("/usr/bin/chromium"), Path("/usr/bin/chromedriver")
#: policies on both domains, a learner with a 2-episode budget, an evgrid policy on a short day; 2 seeds
ARGS = ["compare", "--methods", "random,zero-latent,dispatch,lirl-ddpg,edf", "--scenarios",
        "assembly/J10R3,evgrid/default", "--seeds", "2", "--episodes", "2", "--eval-episodes", "1",
        "--env-opt", "evgrid/default:horizon=24", "--env-opt", "evgrid/default:arrival_scale=8", "--no-reference",
        "--no-progress"]
HAS_DOMAIN_PLOTS = importlib.util.find_spec("cps_lirl.experiments.domain_plots") is not None


@pytest.fixture(scope="module")
def grid(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("report") / "cmp"
    assert cli.main(ARGS + ["--out", str(out)]) == 0
    return out


@pytest.fixture(scope="module")
def driver():
    webdriver = pytest.importorskip("selenium.webdriver", reason="the browser test needs selenium (test extra)")
    from selenium.webdriver.chrome.service import Service

    for p in (CHROMIUM, DRIVER):
        if not p.exists():
            pytest.skip(f"the browser test needs {p} (Debian's chromium and chromium-driver; .ci/run installs them)")
    options = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,2000"):
        options.add_argument(a)
    options.binary_location = str(CHROMIUM)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    d = webdriver.Chrome(service=Service(str(DRIVER)), options=options)
    yield d
    d.quit()


def test_report_in_headless_chromium(grid, driver, tmp_path):
    from PIL import Image

    driver.get((grid / "report.html").resolve().as_uri())
    assert driver.title == "cps-lirl comparison: cmp"
    height = int(driver.execute_script("return document.documentElement.scrollHeight"))
    driver.set_window_size(1280, min(height + 100, 12_000))  # the whole page in one screenshot
    shot = tmp_path / "report.png"
    assert driver.save_screenshot(str(shot))
    img = np.asarray(Image.open(shot).convert("RGB"), dtype=float)
    assert img.shape[1] >= 1200 and img.shape[0] >= 2000
    # not blank: many colours and a real spread of brightness (a white or single-colour page has neither)
    assert len(np.unique(img.reshape(-1, 3)[::7], axis=0)) > 50 and img.std() > 20
    severe = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    assert not severe, severe
    images = driver.execute_script(
        "return Array.from(document.images).map(i => [i.alt, i.complete, i.naturalWidth, i.naturalHeight])")
    # learning curves (2 domains), IQM bars, performance profiles; the domain figures when their module is there
    assert len(images) >= 4 + (8 if HAS_DOMAIN_PLOTS else 0), images  # 8: a figure per method's best cell
    broken = [i for i in images if not i[1] or i[2] == 0 or i[3] == 0]
    assert not broken, broken
    tables = driver.execute_script(
        "return Array.from(document.querySelectorAll('table')).map(t => "
        "[t.rows[0].innerText, Array.from(t.tBodies).reduce((n, b) => n + b.rows.length, 0)])")
    assert len(tables) >= 7, tables  # methods, scenarios, 2 domain tables, tasks, IQM, P(X > Y) matrix
    empty = [t for t in tables if t[1] == 0]
    assert not empty, empty
    text = driver.find_element("tag name", "body").text
    for needle in ("What was run", "assembly: objective", "evgrid: revenue", "Learning curves",
                   "Domain figures of each method's best cell", "Probability of improvement", "Performance profiles",
                   "All 16 planned cells finished"):
        assert needle in text, needle


def test_report_works_offline(grid):
    text = (grid / "report.html").read_text()
    assert not re.search(r"""(src|href)\s*=\s*["']?\s*(https?:)?//""", text, re.I)  # nothing fetched from the web
    assert "<script" not in text.lower() and "<link" not in text.lower()  # no script, CSS inline
    assert not re.search(r"""url\(\s*["']?(https?:)?//""", text, re.I)
    pngs = re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', text)
    assert pngs and all(base64.b64decode(b).startswith(b"\x89PNG\r\n\x1a\n") for b in pngs)


def test_header_states_the_run_and_the_missing_cells(grid):
    cells = load_cells(grid)
    cfg = json.loads((grid / "compare.json").read_text())
    agg = json.loads((grid / "aggregate.json").read_text())
    plan = compare.plan_summary(grid)
    html = report.header(grid, cells, agg, plan)
    assert "cps-lirl 0.1.0" in html and agg["normalisation"].split(":")[0] in html
    for m in ("random", "zero-latent", "dispatch", "lirl-ddpg", "edf"):
        assert f"<td>{m}</td>" in html
    assert "<td>2 episodes</td>" in html and "arrival_scale=8, horizon=24" in html
    assert f"Seeds 0..{cfg['seeds'] - 1}" in html and "All 16 planned cells finished" in html
    # two cells not finished: the header names them
    gone = [c for c in cells if (c["method"], c["seed"]) in {("dispatch", 1), ("edf", 0)}]
    partial = report.header(grid, [c for c in cells if c not in gone], agg, plan)
    assert "Missing: 2 of 16 planned cells not finished" in partial
    assert re.search(r"<td>dispatch</td><td>assembly/J10R3</td><td>-</td><td>1</td>", partial)
    assert re.search(r"<td>edf</td><td>evgrid/default</td><td>-</td><td>0</td>", partial)


def test_every_cell_has_its_export_and_the_best_cell_is_the_best_seed(grid):
    cells = load_cells(grid)
    for c in cells:
        assert (grid / c["export"] / "evaluation.json").is_file(), c["export"]
    best = report.best_cells(cells)
    assert len(best) == 8  # 4 methods on each of the 2 scenarios
    for (scenario, setting, method), c in best.items():
        metric = "objective" if scenario.startswith("assembly") else "revenue"
        values = [o["eval"][metric] for o in cells if (o["scenario"], o["method"]) == (scenario, method)]
        assert c["eval"][metric] == max(values)
    if not HAS_DOMAIN_PLOTS:
        assert "No domain figures: they need matplotlib" in (grid / "report.html").read_text()


def test_curves_against_env_steps_by_hand(tmp_path):
    # two seeds of one learner: episode lengths (env steps) and returns written by hand
    runs = {0: ([10, 10, 20], [1.0, 2.0, 4.0]), 1: ([15, 15, 15], [0.0, 3.0, 3.0])}
    cells = []
    for seed, (lengths, returns) in runs.items():
        run = tmp_path / "runs" / f"s{seed}"
        run.mkdir(parents=True)
        rows = [f"{i},{r},{n},{2 * n}" for i, (n, r) in enumerate(zip(lengths, returns))]
        (run / "episodes.csv").write_text("episode,charts/episodic_return,steps,charts/length\n" + "\n".join(rows))
        cells.append({"scenario": "assembly/J10R3", "setting": "", "method": "lirl-ddpg", "seed": seed,
                      "run": f"runs/s{seed}"})
    (c,) = report.learning_curves(tmp_path, cells).values()
    # seed 0 ends its episodes at 10, 20, 40 steps; seed 1 at 15, 30, 45: the common grid spans 15 .. 40
    assert c.seeds == [0, 1] and c.total_steps == [40.0, 45.0]
    np.testing.assert_allclose(c.steps, [15.0, 27.5, 40.0])
    # seed 0 at 15: halfway 1 -> 2 = 1.5; at 27.5: 2 + (7.5 / 20) * 2 = 2.75; at 40: 4
    # seed 1 at 15: 0; at 27.5: 0 + (12.5 / 15) * 3 = 2.5; at 40: 3
    np.testing.assert_allclose(c.returns, [[1.5, 2.75, 4.0], [0.0, 2.5, 3.0]])
    # where the env's count is blank, the loop's steps (charts/length, here twice the env's) are the length
    for seed, (lengths, returns) in runs.items():
        rows = [f"{i},{r},,{2 * n}" for i, (n, r) in enumerate(zip(lengths, returns))]
        (tmp_path / "runs" / f"s{seed}" / "episodes.csv").write_text(
            "episode,charts/episodic_return,steps,charts/length\n" + "\n".join(rows))
    (c,) = report.learning_curves(tmp_path, cells[:1]).values()
    assert c.total_steps == [80.0]
    np.testing.assert_allclose(c.steps, [20.0, 50.0, 80.0])
    np.testing.assert_allclose(c.returns, [[1.0, 2.0 + 10 / 40 * 2, 4.0]])
