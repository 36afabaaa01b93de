"""Figures and animations of runs. Plots import the library; the library never imports them."""

from smedirl.viz.animate import HUMAN_COLOR, ROBOT_COLOR, frame_rows, render_frames, render_log
from smedirl.viz.timelapse import plot_timelapse

__all__ = ["HUMAN_COLOR", "ROBOT_COLOR", "frame_rows", "plot_timelapse", "render_frames", "render_log"]
