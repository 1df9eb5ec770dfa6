"""Detrive simulator side: the protocol mirror and the simulator adapters.

* :mod:`detrive_sim.protocol`: messages, codec and keys (pure Python + numpy);
* adapters (MuJoCo, SUMO) and the simulator-side runtime arrive with their issues.
"""

__version__ = "0.1.0"
