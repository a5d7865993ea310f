"""What every backend shares: the lowering of a plan (shared subexpressions), the encoding of text from
a spec, the Jinja environment, and the runtime parts copied into each solver (``ikgen.backends`` holds
the printers)."""
