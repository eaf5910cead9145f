"""Where a plan is searched in SUMO: the probe that runs a trial, the rules a step is kept by, the
screening of candidate plans per period, the own-phase search and the refinements."""
