"""FaultLatch: one line when a fault starts or changes, one when it ends."""
from cae_explore.faults import FaultLatch


def test_a_fault_is_reported_once_until_it_changes_or_clears():
    latch = FaultLatch()
    assert latch.report("scan", "blind") and not latch.report("scan", "blind")
    assert latch.report("scan", "stamp")  # another cause: a new line
    assert latch.report("odom", "jump") and latch.any()
    assert latch.clear("scan") == "stamp" and latch.clear("scan") is None
    assert latch.clear("odom") == "jump" and not latch.any()
    assert latch.report("scan", "blind")  # the same fault again later: a new line
