"""Analysis and planning code shared by the workflow scripts, the figures and the tests.

Plain numpy, xarray and h5py only. The layouts read and written here are docs/data-format.md.
"""
