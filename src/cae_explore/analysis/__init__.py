"""Analysis: benchmark tables from trial results (and, later, from bags)."""
