# The people the explorer's laser tracker sees at one scan (cae_explorer ~people).
Header header                 # stamp: the scan's; frame_id: the odom frame
TrackedPerson[] people
