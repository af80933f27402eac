"""Body and rheology tables: reading TOML values with units (:mod:`~freqlib.catalogue.tomlvalues`),
the bundled and user body files (:mod:`~freqlib.catalogue.bodyfile`, schema docs/body-schema.md),
rheology files read and written (:mod:`~freqlib.catalogue.rheologyfile`), the seed's Tables 1 and 2
(Section parametersef; :mod:`~freqlib.catalogue.seedtables`), the summary of a body's derived
quantities (:mod:`~freqlib.catalogue.summary`) and the list of bundled bodies and the
installation (:mod:`~freqlib.catalogue.listing`).  Files are read here and only here.
"""
