"""smedirl: Smooth Maximum Entropy Deep IRL for implicit social navigation.

A robot and a human cross a narrow door from opposite sides; the robot learns from a few
demonstrations, with S-MEDIRL, a reward map per time step and plans on it.
"""

__version__ = "0.1.0"
