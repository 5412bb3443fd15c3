"""Building turbobearing's FMUs (``turbobearing fmu build``): the pythonfmu slave classes of ``fmu_src/``
with the vendored package, the model file and the C front (``fmi2_front.c``) that makes the binary safe
for any host. Not vendored into the FMUs."""
