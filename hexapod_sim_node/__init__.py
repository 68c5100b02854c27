"""pybullet RHex-style hexapod with TDR-SLIP legs, force plates and a sim clock."""
