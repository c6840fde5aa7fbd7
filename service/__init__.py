"""REST service, persistence, job engines and the command-line interface (layer 4)."""
__version__ = "0.1.0"
