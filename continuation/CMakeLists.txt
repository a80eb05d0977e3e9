# The generic pseudo-arclength continuation engine (issue 4) lives here.
