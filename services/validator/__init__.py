"""The validator service: task-plan checks, GAT attention, Hamiltonian routes."""
