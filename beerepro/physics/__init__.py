"""Pure numerics, one module per supplementary text. SI floats/arrays in and out."""
