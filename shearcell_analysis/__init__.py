"""The reductions: a kernel run file (H5MD) into NetCDF, and the reduced runs of a study into
one file. Nothing else: run planning and the results page are workflow code (workflow/lib/).

the contract package is the one reader and writer of the layouts of docs/data-format.md; plain numpy,
xarray and h5py only.
"""
