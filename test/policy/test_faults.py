"""FaultLatch: one line per kind of fault while a source is bad, one when it is good again."""
from cae_explore.faults import FaultLatch


def test_each_kind_of_fault_is_reported_once_until_the_source_is_good():
    latch = FaultLatch()
    assert latch.report("scan", "blind") and not latch.report("scan", "blind")
    assert latch.report("scan", "stamp")  # another kind: a new line
    assert not latch.report("scan", "blind")  # flapping back: already said
    assert latch.report("odom", "jump") and latch.any()
    assert latch.clear("scan") == {"blind", "stamp"} and latch.clear("scan") is None
    assert latch.clear("odom") == {"jump"} and not latch.any()
    assert latch.report("scan", "blind")  # the same fault again later: a new line
