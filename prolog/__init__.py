"""The SWI-Prolog modules, installed as package data of `tooluse.prolog` and found with importlib.resources."""
