"""Reports and figures (matplotlib Figure API): the atlas report and the experiment analysis."""
