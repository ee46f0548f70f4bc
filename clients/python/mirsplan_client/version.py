"""The client's version: the project's (project() in CMakeLists.txt), which a test checks."""

__version__ = "0.2.0"
