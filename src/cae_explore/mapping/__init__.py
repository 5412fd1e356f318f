"""Mapping: the log-odds occupancy grid the explorer records (and the paper's map size)."""
from .grid import GridParams, MapBoundsError, MapFileError, OccupancyGrid, save_map_files

__all__ = ["GridParams", "MapBoundsError", "MapFileError", "OccupancyGrid", "save_map_files"]
