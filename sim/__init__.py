"""MuJoCo simulation of the construction robot executing a program through the control core (layer 3)."""
