"""Mapping: the log-odds occupancy grid the explorer records (and the paper's map size)."""
from .grid import GridParams, MapFileError, OccupancyGrid, save_map_files

__all__ = ["GridParams", "MapFileError", "OccupancyGrid", "save_map_files"]
