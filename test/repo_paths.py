"""Where the tests find the repository's files: one definition for every test module."""
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "test" / "data"      # small worlds and maps made for the tests
WORLDS = REPO / "worlds"           # the shipped worlds
