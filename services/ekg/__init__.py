"""The EKG service: the Embodied Knowledge Graph, its scenes, observations and events."""
