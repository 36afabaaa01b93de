"""Scenes: static geometry, occupancy grids, costmaps, top-down images, shortest paths."""

from smedirl.scene.grid import Grid
from smedirl.scene.io import load_scene, shared_scene
from smedirl.scene.model import Door, Lookout, Obstacle, Region, Scene
from smedirl.scene.paths import PathField, path_field, reachable

__all__ = [
    "Door",
    "Grid",
    "Lookout",
    "Obstacle",
    "PathField",
    "Region",
    "Scene",
    "load_scene",
    "path_field",
    "reachable",
    "shared_scene",
]
