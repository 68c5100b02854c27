"""Numbers from experiments: strides from force-plate data, and the findings the atlas supports."""
