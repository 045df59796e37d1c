"""nbval runs every notebook as a test; shrink work under test (carebook.running_as_test)."""

import os

os.environ.setdefault("CAREBOOK_TEST", "1")
os.environ.setdefault("MPLBACKEND", "Agg")
