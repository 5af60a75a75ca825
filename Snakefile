# The one wiring file of the replication: configuration, validation, rules, targets.
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"


# The report's introduction: the paper's replication, or a run of a system of the user's.
report: "workflow/report/workflow.rst" if SYSTEM.paper else "workflow/report/system.rst"


include: "workflow/rules/derive.smk"
include: "workflow/rules/solve.smk"
include: "workflow/rules/table.smk"
include: "workflow/rules/realization.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/manifest.smk"
include: "workflow/rules/study.smk"
include: "workflow/rules/maps.smk"
include: "workflow/rules/crosschecks.smk"
include: "workflow/rules/direct.smk"
include: "workflow/rules/parameters.smk"
include: "workflow/rules/reports.smk"


rule all:
    input:
        final_output(),


# The last lines of a run: warnings by model, where the reports are, Table 1's verdict.
onsuccess:
    print(summary(), file=sys.stderr)


onerror:
    print(summary(failed=True), file=sys.stderr)
