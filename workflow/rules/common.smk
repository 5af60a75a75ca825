# Load and validate the configuration; name the result folders and the package sources.
import sys
from pathlib import Path

from snakemake.utils import validate

from brachistochrone.settings import ConfigError, cases, check

validate(config, "../schemas/config.schema.yaml")
try:
    check(config)
except ConfigError as error:
    sys.exit(f"Configuration error: {error}")

MODEL = config["model"]
# The default model writes where the paper's artifacts are expected; variants keep their own.
RESULTS = "results" if MODEL == "as_printed" else f"results/{MODEL}"
FIGURES = "paper_figures" if MODEL == "as_printed" else f"paper_figures/{MODEL}"
CASES = cases(config)
# Package sources are inputs, so editing the physics re-runs what depends on it.
PACKAGE = sorted(str(p) for p in Path("src/brachistochrone").rglob("*.py"))
CODE = f"{RESULTS}/derivation/reduced.py"
TABLE1 = [f"{FIGURES}/table1.{ext}" for ext in ("csv", "md", "tex")]
# The diff against the printed Table 1 is meaningful for the paper's model only.
COMPARE = MODEL == "as_printed"
MODEL_SETTINGS = dict(
    model=MODEL, physical=config["params"], boundary=config["boundary"]
)


def solution(case):
    return f"{RESULTS}/cases/E0={case}/solution.json"


def solve_extra_inputs(wildcards):
    """The critical case needs the computed critical energy."""
    if wildcards.case == "critical":
        return {"critical": f"{RESULTS}/critical_energy.json"}
    return {}
