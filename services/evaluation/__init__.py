"""The evaluation: the scenarios of `eval/scenarios/` run against a stack, the paper's
metrics (ARR, TSR, SCR, PT, EMR) per configuration, the ablations, the report."""
