"""The models (Baxter, scenarios, tool sets), installed as package data of `tooluse.models` (Drake's package
`tooluse`, models/package.xml) and found with importlib.resources."""
