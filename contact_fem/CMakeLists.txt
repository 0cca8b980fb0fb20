# The finite-element solver of one axisymmetric grain contact (deal.II).
