#!/usr/bin/python3
"""Write an XDMF sidecar for a run.h5, so that ParaView (and VisIt) open the snapshots.

    xdmf.py RUN.h5 [OUT.xdmf]        (default OUT: RUN.h5 with the suffix .xdmf)

The sidecar holds no data: it is a temporal collection with one grid per position snapshot,
each pointing by HDF5 hyperslab into the run file's H5MD datasets (docs/data-format.md §1):

  geometry  XY        /particles/disks/position/value[k]          [N, 2] m
  radius    node      /particles/disks/radius                     [N] m
  species   node      /particles/disks/species                    [N]
  mass      node      /particles/disks/mass                       [N] kg
  velocity  node      /particles/disks/velocity/value[k]          [N, 2] m s-1
  angular_velocity    /particles/disks/angular_velocity/value[k]  [N] s-1
  time                /particles/disks/position/time[k]           (the grid's <Time>, s)

Each disk is one Polyvertex point; in ParaView show them with the "Point Gaussian"
representation scaled by `radius` (docs/viewing.md, or `paraview --script=workflow/scripts/paraview_disks.py`).
The file name inside is relative ("run.h5"), so the pair can be moved together.
"""
import argparse
import json
import os
import sys
from pathlib import Path
from xml.sax.saxutils import quoteattr

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run_frames import open_frames  # noqa: E402

XDMF_TYPES = {  # numpy kind, itemsize -> (NumberType, Precision)
    ("f", 8): ("Float", 8), ("f", 4): ("Float", 4),
    ("i", 8): ("Int", 8), ("i", 4): ("Int", 4), ("i", 2): ("Int", 2), ("i", 1): ("Char", 1),
    ("u", 8): ("UInt", 8), ("u", 4): ("UInt", 4), ("u", 2): ("UInt", 2), ("u", 1): ("UChar", 1),
}


def _type(ds):
    key = (ds["dtype"].kind, ds["dtype"].itemsize)
    if key not in XDMF_TYPES:
        raise SystemExit(f"xdmf: no XDMF number type for {ds['path']} ({ds['dtype']})")
    nt, prec = XDMF_TYPES[key]
    return f'NumberType="{nt}" Precision="{prec}"'


def _dims(shape):
    return " ".join(str(int(s)) for s in shape)


def _hdf_item(h5name, ds, name=None):
    named = f' Name="{name}"' if name else ""
    return (f'<DataItem{named} Dimensions="{_dims(ds["shape"])}" {_type(ds)} Format="HDF">'
            f'{h5name}:{ds["path"]}</DataItem>')


def _slab(h5name, ds, k, dialect):
    """Row k of a [T, ...] dataset as a hyperslab of it (start k, stride 1, count 1 x the rest).

    XDMF 2 spells it as a HyperSlab DataItem around the HDF DataItem; ParaView's Xdmf3 readers
    skip such arrays ("unrecognized array type") or crash on them as geometry, and read instead
    the Xdmf3 heavy-data descriptor `file:/path|start:stride:count:dataspace`, which the XDMF 2
    reader does not know. Hence one sidecar per dialect (write_xdmf)."""
    shape = ds["shape"]
    rank = len(shape)
    start = [k] + [0] * (rank - 1)
    stride = [1] * rank
    count = [1] + list(shape[1:])
    out_dims = _dims(shape[1:])
    if dialect == "xdmf3":
        return (f'<DataItem Dimensions="{out_dims}" {_type(ds)} Format="HDF">{h5name}:{ds["path"]}'
                f'|{_dims(start)}:{_dims(stride)}:{_dims(count)}:{_dims(shape)}</DataItem>')
    return (f'<DataItem ItemType="HyperSlab" Dimensions="{out_dims}" Type="HyperSlab">'
            f'<DataItem Dimensions="3 {rank}" Format="XML">{_dims(start)} {_dims(stride)} {_dims(count)}</DataItem>'
            f'{_hdf_item(h5name, ds)}</DataItem>')


def xdmf_text(layout, h5name, dialect="xdmf3"):
    """The XDMF document (dialect "xdmf3" or "xdmf2") for a run's layout (run_frames.Frames.layout)."""
    ds = layout["datasets"]
    n = layout["n_disks"]
    version = "3.0" if dialect == "xdmf3" else "2.0"
    static = [k for k in ("radius", "species", "mass") if k in ds]
    lines = ['<?xml version="1.0" encoding="utf-8"?>',
             f'<!-- {dialect} sidecar written by workflow/scripts/xdmf.py: every value lives in {h5name} -->',
             f'<Xdmf xmlns:xi="http://www.w3.org/2001/XInclude" Version="{version}">',
             '<Domain>',
             # the numbers a viewer needs to normalise (workflow/scripts/paraview_disks.py reads them)
             f'<Information Name="shearcell" Value={quoteattr(json.dumps(layout["meta"], sort_keys=True))}/>',
             ]
    if dialect == "xdmf3":
        # Without a connectivity the Xdmf3 readers make points but no vertex cells (nothing shows
        # as a Surface); the N indices are written once and XIncluded by every snapshot.
        lines.append(f'<Topology Name="vertices" TopologyType="Polyvertex" NumberOfElements="{n}" '
                     f'NodesPerElement="1"><DataItem Dimensions="{n}" NumberType="Int" Precision="4" Format="XML">'
                     + " ".join(map(str, range(n))) + '</DataItem></Topology>')
        topology = '<xi:include xpointer="xpointer(/Xdmf/Domain/Topology[1])"/>'
    else:
        topology = f'<Topology TopologyType="Polyvertex" NumberOfElements="{n}" NodesPerElement="1"/>'
    lines.append('<Grid Name="disks" GridType="Collection" CollectionType="Temporal">')
    for k, t in enumerate(layout["times"]):
        lines += [f'<Grid Name="snapshot {k}" GridType="Uniform">',
                  f'<Time Value="{t!r}"/>',
                  topology,
                  f'<Geometry GeometryType="XY">{_slab(h5name, ds["position"], k, dialect)}</Geometry>']
        for key in static:
            lines.append(f'<Attribute Name="{key}" AttributeType="Scalar" Center="Node">'
                         f'{_hdf_item(h5name, ds[key])}</Attribute>')
        lines += [f'<Attribute Name="velocity" AttributeType="Vector" Center="Node">'
                  f'{_slab(h5name, ds["velocity"], k, dialect)}</Attribute>',
                  f'<Attribute Name="angular_velocity" AttributeType="Scalar" Center="Node">'
                  f'{_slab(h5name, ds["angular_velocity"], k, dialect)}</Attribute>',
                  '</Grid>']
    lines += ['</Grid>', '</Domain>', '</Xdmf>']
    return "\n".join(lines) + "\n"


DIALECTS = {".xdmf": "xdmf3", ".xdmf2": "xdmf2"}


def write_xdmf(run_path, out=None):
    """Write RUN.xdmf (XDMF 3) and RUN.xdmf2 (XDMF 2) beside RUN.h5, or the one file `out`
    (its suffix picks the dialect). Returns the files written and the layout."""
    run_path = Path(run_path)
    outs = [Path(out)] if out else [run_path.with_suffix(sfx) for sfx in DIALECTS]
    with open_frames(run_path) as fr:
        layout = fr.layout()
    for path in outs:
        if path.suffix not in DIALECTS:
            raise SystemExit(f"xdmf: {path}: the suffix must be one of {sorted(DIALECTS)}")
        # the data file by its path relative to the sidecar, so that both move together
        h5name = os.path.relpath(run_path.resolve(), path.resolve().parent)
        partial = path.with_name(path.name + ".partial")
        partial.write_text(xdmf_text(layout, h5name, DIALECTS[path.suffix]))
        os.replace(partial, path)
    return outs, layout


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", help="run.h5")
    p.add_argument("out", nargs="?", help="the .xdmf to write (default: beside RUN, same stem)")
    a = p.parse_args(argv)
    outs, layout = write_xdmf(a.run, a.out)
    print(f"xdmf: wrote {', '.join(map(str, outs))}: {layout['n_disks']} disks, {len(layout['times'])} snapshots",
          file=sys.stderr)


if __name__ == "__main__":
    main()
