"""The tidal side of the guiding motion (seed Sections tidaldef, secprestress, Appendix hansen,
Appendix Boue): exact Hansen coefficients (:mod:`~freqlib.tides.hansen`), the tidal coefficients
c1, c2, c3, ξ and Peale's equation for the Cassini state (:mod:`~freqlib.tides.coefficients`), the
mean tide's prestress and the fossil deformation (:mod:`~freqlib.tides.prestress`), and a body's
orbit-dependent derived quantities computed once, the record a model carries
(:mod:`~freqlib.tides.derived`).
"""
