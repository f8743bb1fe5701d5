"""Expert data collection (``policy collect``): the recording agent, writer and driver.

``CollectorAgent`` (``collector``) is the privileged expert plus the paper's data rig;
``FrameWriter`` (``writer``) writes a route folder (``policy.data.layout``);
``collect`` (``run``) drives the leaderboard runner over a suite. numpy only.
"""
