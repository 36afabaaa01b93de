"""A test policy that holds the robot at its start."""


class Stand:
    """Heads for its own start every period: the robot stands where it began."""

    name, privileged = "stand", False

    def reset(self, task):
        """Remember the start."""
        self.here = tuple(task.robot_start)

    def act(self, obs):
        """Stay."""
        return self.here
