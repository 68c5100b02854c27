"""File formats and wire formats: CDR, bags (write, read, salvage), params files, tf frames."""
