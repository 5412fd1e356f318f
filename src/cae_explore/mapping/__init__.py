"""Mapping: the log-odds occupancy grid the explorer records (and the paper's map size)."""
from .grid import GridParams, MapFileError, OccupancyGrid

__all__ = ["GridParams", "MapFileError", "OccupancyGrid"]
