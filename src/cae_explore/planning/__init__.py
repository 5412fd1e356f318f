"""Planning: the candidate store, the selection heuristics, the exploration state machine."""
from .controller import GoToPointParams, go_to_point
from .explorer import Decision, Explorer, ExplorerParams
from .selection import SelectionParams, candidate_costs
from .store import CandidateStore, StoreParams

__all__ = ["GoToPointParams", "go_to_point", "Decision", "Explorer", "ExplorerParams",
           "SelectionParams", "candidate_costs", "CandidateStore", "StoreParams"]
