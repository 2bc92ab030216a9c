"""GAT attention over the task's subgraph: which nodes are most safety-critical.

It ranks (what to check first, what to monitor and how often, what to show a
person); it never waives a check.
"""
