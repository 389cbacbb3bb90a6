# The default controller in double precision (for tests on the shipped double models).
scalar: double
