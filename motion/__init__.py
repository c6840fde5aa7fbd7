"""Robot mathematics and the motion-control core (layer 1: numpy, scipy, ruckig, ompl, fcl, trimesh)."""
