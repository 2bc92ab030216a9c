"""Plan execution on the simulated robot, under the runtime safety monitor: the
execution's model, the runner (a stack of mixins: base, monitoring, navigation,
manipulation) and the pure monitor."""

from services.bridge.execution.model import Abort, Execution, Hooks, ObstacleCommand
from services.bridge.execution.navigation import obstacle_point
from services.bridge.execution.runner import Runner

__all__ = ["Abort", "Execution", "Hooks", "ObstacleCommand", "Runner", "obstacle_point"]
