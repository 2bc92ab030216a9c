"""What several services share, as plain functions and models with no I/O: plan
normalisation's parts (primitives, quantities), scene documents, observations,
routing."""
