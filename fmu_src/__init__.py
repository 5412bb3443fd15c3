"""pythonfmu slave classes of the turbobearing FMUs (built by ``turbobearing fmu build``); see README.md here."""
