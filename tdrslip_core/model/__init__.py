"""The TDR-SLIP template: parameters, stance/flight dynamics, the compiled kernel and one stride."""
