"""Running many things: atlas sweeps on Dask, experiments as process graphs, campaigns of them."""
