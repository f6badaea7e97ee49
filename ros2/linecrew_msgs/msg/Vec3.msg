# A point or displacement in the site frame (x east, y north, z up), metres.
float64 x
float64 y
float64 z
