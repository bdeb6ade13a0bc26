"""Run by pvbatch (tests/test_xdmf.py): open an XDMF file with one of ParaView's readers and
write what ParaView sees (time steps, and the points and arrays of some of them) to an .npz.

    pvbatch tests/pv_read_xdmf.py FILE.xdmf READER OUT.npz STEP [STEP ...]
"""
import sys

import numpy as np
from paraview import servermanager as sm
from paraview import simple
from vtk.util.numpy_support import vtk_to_numpy

path, reader_name, out = sys.argv[1:4]
steps = [int(s) for s in sys.argv[4:]]
cls = getattr(simple, reader_name)
reader = cls(FileNames=[path]) if reader_name == "XDMFReader" else cls(FileName=[path])
reader.UpdatePipelineInformation()
times = np.array(reader.TimestepValues, float)
result = {"times": times}
for k in steps:
    reader.UpdatePipeline(times[k])
    data = sm.Fetch(reader)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    result[f"points_{k}"] = vtk_to_numpy(data.GetPoints().GetData()).copy()  # a view dies with data
    result[f"cells_{k}"] = np.array(data.GetNumberOfCells())
    pd = data.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        result[f"{pd.GetArrayName(i)}_{k}"] = vtk_to_numpy(pd.GetArray(i)).copy()
np.savez(out, **result)
print(f"pv_read_xdmf: {reader_name} read {len(times)} steps of {path}")
