"""Perception: scans to checked beams, CAE cluster points and GDAE's points of interest."""
from .clusters import ClusterParams, cluster_candidates
from .odometry import OdometryError, OdometryGate, pose_from_fields
from .poi import PoiParams, gdae_points
from .scan import Beams, ScanError, bin_scan, check_scan

__all__ = ["ClusterParams", "cluster_candidates", "PoiParams", "gdae_points", "Beams",
           "ScanError", "bin_scan", "check_scan", "OdometryError", "OdometryGate",
           "pose_from_fields"]
