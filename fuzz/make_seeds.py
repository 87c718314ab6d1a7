#!/usr/bin/env python3
# Copyright (c) 2026 the skelhex authors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the seed corpus of every fuzz target, fuzz/corpus/<target>/: a few tiny valid files
of each format and layout the reader knows (run it after changing it)."""
import base64
import os
import shutil
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
TETRA_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
CUBE_V = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
HEX = (0, 1, 3, 2, 4, 5, 7, 6)  # CUBE_V in VTK hexahedron order


def text(rows):
    return "".join(r + "\n" for r in rows)


def surface_seeds():
    obj = text(["v %g %g %g" % p for p in TETRA_V] + ["f %d %d %d" % tuple(i + 1 for i in f)
                                                      for f in TETRA_F])
    obj_mixed = text(["# comment", "o tetra", "v 0 0 0", "v 1 0 0", "vt 0 0", "vn 0 0 1",
                      "v 0 1 0 # third", "v +0 0 1e0", "f 1/1/1 3//1 2", "f -4 -3 -1",
                      "f 1 4 3 3", "f 2 3 4"])
    off = "OFF\n4 4 0\n" + text(["%g %g %g" % p for p in TETRA_V] +
                                ["3 %d %d %d" % f for f in TETRA_F])
    coff = "COFF 4 4 6 # counts on the header line\n" + text(
        ["%g %g %g 255 0 0 255" % p for p in TETRA_V] + ["3 %d %d %d 1 2 3" % f for f in TETRA_F])
    ply_head = ("ply\nformat %s 1.0\ncomment tetra\nelement vertex 4\nproperty float x\n"
                "property float y\nproperty float z\nelement face 4\n"
                "property list uchar int vertex_indices\nend_header\n")
    ply_ascii = ply_head % "ascii" + text(["%g %g %g" % p for p in TETRA_V] +
                                          ["3 %d %d %d" % f for f in TETRA_F])
    ply_le = (ply_head % "binary_little_endian").encode()
    ply_le += b"".join(struct.pack("<3f", *p) for p in TETRA_V)
    ply_le += b"".join(struct.pack("<B3i", 3, *f) for f in TETRA_F)
    ply_be = ("ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty double x\n"
              "property double y\nproperty double z\nproperty uchar red\n"
              "element face 4\nproperty list ushort uint vertex_index\nproperty short flags\n"
              "element edge 1\nproperty int a\nend_header\n").encode()
    ply_be += b"".join(struct.pack(">3dB", *p, 7) for p in TETRA_V)
    ply_be += b"".join(struct.pack(">H3Ih", 3, *f, -1) for f in TETRA_F)
    ply_be += struct.pack(">i", 5)
    stl_ascii = "solid tetra\n"
    for f in TETRA_F:
        stl_ascii += "facet normal 0 0 0\nouter loop\n"
        stl_ascii += "".join("vertex %g %g %g\n" % TETRA_V[i] for i in f)
        stl_ascii += "endloop\nendfacet\n"
    stl_ascii += "endsolid tetra\n"
    stl_binary = b"tetra".ljust(80, b" ") + struct.pack("<I", len(TETRA_F))
    for f in TETRA_F:
        stl_binary += struct.pack("<12fH", 0, 0, 0, *[c for i in f for c in TETRA_V[i]], 0)
    return {
        "surface_obj": {"tetra.obj": obj, "mixed.obj": obj_mixed},
        "surface_off": {"tetra.off": off, "colours.off": coff},
        "surface_ply": {"ascii.ply": ply_ascii, "little_endian.ply": ply_le,
                        "big_endian.ply": ply_be},
        "surface_stl": {"ascii.stl": stl_ascii, "binary.stl": stl_binary},
        "surface_repair": {"tetra.obj": obj, "defects.obj": repair_seed()},
    }


def repair_seed():
    """A cube with what the repair mends: a missing triangle, a flipped one, a degenerate one
    and an unused point."""
    faces = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
             (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5)]
    faces[3] = (5, 6, 7)
    faces.append((0, 1, 1))
    return text(["v %g %g %g" % p for p in CUBE_V + [(9, 9, 9)]] +
                ["f %d %d %d" % tuple(i + 1 for i in f) for f in faces])


def skeleton_seeds():
    skel = text(["ID Cx Cy Cz RADIUS #NEIGHBORS NEIGHBORS_LIST", "3",
                 "0 0 0 0 0.5 1 1", "1 1 0 0 0.5 2 0 2", "2 2 0 0 0.25 1 1"])
    skel_loose = text(["3", "", "5 0 0 0 1 1 7", "7 1 0 0 1 2 5 9", "9 +2 0 0 1e-1 1 7",
                       "extra line"])
    cg_starlab = text(["# D:3 NV:3 NE:4", "v 0 0 0 0.5", "v 1 0 0 0.5", "v 2 0 0 0.5",
                       "e 1 2", "e 2 1", "e 2 3", "e 3 2"])
    cg_cgogn = text(["# D:3 NV:3 NE:2", "v 0 0 0", "v 1 0 0", "v 2 0 0", "e 0 1", "e 1 2"])
    cgr = text(["# D:3 NV:4 NE:3", "v 0 0 0 0.5", "v 1 0 0 0.5", "v 1 1 0 0.5",
                "v 1 0 1 0.5", "e 0 1", "e 1 2", "e 1 3"])
    obj = text(["# skeleton", "# r 0.5", "v 0 0 0", "# r 0.25", "v 1 0 0", "v 2 0 0 0.75",
                "l 1 2 3"])
    obj_relative = text(["v 0 0 0", "v 1 0 0", "v 2 0 0 1 1", "l 1/1 -2", "l -2 -1", "l 3",
                         "f 1 2 3"])
    return {
        "skeleton_skel": {"line.skel": skel, "loose.skel": skel_loose},
        "skeleton_cg": {"starlab.cg": cg_starlab, "cgogn.cg": cg_cgogn},
        "skeleton_cgr": {"star.cgr": cgr},
        "skeleton_obj": {"polyline.obj": obj, "relative.obj": obj_relative},
    }


def binary_vtu_seed():
    """The cube as skelhex writes .vtu: raw appended arrays, UInt64 headers, zlib blocks."""
    arrays = [("Float64", "Points", 3, struct.pack("<24d", *[c for p in CUBE_V for c in p])),
              ("Int64", "connectivity", 1, struct.pack("<8q", *HEX)),
              ("Int64", "offsets", 1, struct.pack("<q", 8)), ("UInt8", "types", 1, bytes([12]))]
    xml, appended = [], b""
    for type_, name, components, raw in arrays:
        block = zlib.compress(raw)
        xml.append('<DataArray type="%s" Name="%s" NumberOfComponents="%d" format="appended" '
                   'offset="%d"/>' % (type_, name, components, len(appended)))
        appended += struct.pack("<4Q", 1, len(raw), len(raw), len(block)) + block
    head = text(['<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" '
                 'header_type="UInt64" compressor="vtkZLibDataCompressor">', "<UnstructuredGrid>",
                 '<Piece NumberOfPoints="8" NumberOfCells="1">', "<Points>", xml[0], "</Points>",
                 "<Cells>"] + xml[1:] + ["</Cells>", "</Piece>", "</UnstructuredGrid>",
                                         '<AppendedData encoding="raw">'])
    return head.encode() + b"_" + appended + b"\n</AppendedData>\n</VTKFile>\n"


def binary_msh_seed():
    """The cube in Gmsh 4.1 binary: one node block, a quad and a hex block."""
    nodes = struct.pack("<4Q", 1, 8, 1, 8) + struct.pack("<3iQ", 3, 1, 0, 8)
    nodes += struct.pack("<8Q", *range(1, 9)) + struct.pack("<24d", *[c for p in CUBE_V for c in p])
    elements = struct.pack("<4Q", 2, 2, 1, 2) + struct.pack("<3iQ", 2, 1, 3, 1) + struct.pack("<5Q", 1, 1, 2, 3, 4)
    elements += struct.pack("<3iQ", 3, 1, 5, 1) + struct.pack("<9Q", 2, *[i + 1 for i in HEX])
    return (b"$MeshFormat\n4.1 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n"
            b"$PhysicalNames\n1\n3 1 \"volume\"\n$EndPhysicalNames\n"
            b"$Nodes\n" + nodes + b"\n$EndNodes\n$Elements\n" + elements + b"\n$EndElements\n")
def vtp_block(data, zlib_header, header="<I"):
    """An array's bytes as VTK writes them: a size header, or zlib block sizes and one block."""
    if not zlib_header:
        return struct.pack(header, len(data)) + data
    packed = zlib.compress(data)
    return struct.pack(header[0] + header[1:] * 4, 1, len(data), len(data), len(packed)) + packed


def vtp(points, arrays, encoding, zlib_header=False, header="<I", extra_point_data=""):
    """A PolyData file of TETRA_V and the cell arrays (section, connectivity, offsets)."""
    blocks, tags = [], []
    xyz = struct.pack("<%dd" % (3 * len(points)), *[c for p in points for c in p])
    def array(type_, name, data, ascii_values, components=""):
        if encoding == "ascii":
            return '<DataArray type="%s" Name="%s"%s format="ascii">%s</DataArray>' % (
                type_, name, components, " ".join("%g" % v for v in ascii_values))
        block = vtp_block(data, zlib_header, header)
        if encoding == "binary":
            return '<DataArray type="%s" Name="%s"%s format="binary">%s</DataArray>' % (
                type_, name, components, base64.b64encode(block).decode())
        offset = sum(len(b) for b in blocks)
        blocks.append(base64.b64encode(block) if encoding == "base64" else block)
        return '<DataArray type="%s" Name="%s"%s format="appended" offset="%d"/>' % (
            type_, name, components, offset)
    body = '<Points>%s</Points>' % array("Float64", "Points", xyz, [c for p in points for c in p],
                                         ' NumberOfComponents="3"')
    counts = ""
    for section, connectivity, offsets in arrays:
        conn = struct.pack("<%dq" % len(connectivity), *connectivity)
        offs = struct.pack("<%dq" % len(offsets), *offsets)
        body += "<%s>%s%s</%s>" % (section, array("Int64", "connectivity", conn, connectivity),
                                   array("Int64", "offsets", offs, offsets), section)
        counts += ' NumberOf%s="%d"' % (section, len(offsets))
    head = ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="%s"%s>\n<PolyData><Piece NumberOfPoints="%d"%s>%s%s</Piece></PolyData>\n' % (
                "UInt64" if header == "<Q" else "UInt32",
                ' compressor="vtkZLibDataCompressor"' if zlib_header else "", len(points), counts,
                extra_point_data, body))
    if encoding in ("ascii", "binary"):
        return (head + "</VTKFile>\n").encode()
    return (head + '<AppendedData encoding="%s">_' % ("raw" if encoding == "raw" else "base64")).encode() + \
        b"".join(blocks) + b"</AppendedData></VTKFile>\n"


def vessel_seeds():
    tris = [c for f in TETRA_F for c in f]
    polys = [("Polys", tris[:9] + [1, 2, 3, 3], [3, 6, 9, 13])]
    lines = [("Lines", [0, 1, 2, 0, 1, 3], [3, 6])]
    radius = ('<PointData><DataArray type="Float64" Name="MaximumInscribedSphereRadius" '
              'format="ascii">0.5 0.5 0.25 0.25</DataArray></PointData>')
    legacy = "# vtk DataFile Version 3.0\ntetra\n%s\nDATASET POLYDATA\nPOINTS 4 float\n"
    legacy_ascii = (legacy % "ASCII") + text(["%g %g %g" % p for p in TETRA_V] + ["POLYGONS 4 16"] +
                                              ["3 %d %d %d" % f for f in TETRA_F])
    legacy_binary = (legacy % "BINARY").encode() + struct.pack(">12f", *[c for p in TETRA_V for c in p]) + \
        b"\nPOLYGONS 4 16\n" + struct.pack(">16i", *[v for f in TETRA_F for v in (3,) + f]) + b"\n"
    legacy_51 = ("# vtk DataFile Version 5.1\ntetra\nASCII\nDATASET POLYDATA\nPOINTS 4 double\n" +
                 text(["%g %g %g" % p for p in TETRA_V]) + "METADATA\nINFORMATION 0\n\n" +
                 "POLYGONS 5 12\nOFFSETS vtktypeint64\n0 3 6 9 12\nCONNECTIVITY vtktypeint64\n" +
                 " ".join(str(v) for v in tris) + "\n")
    swc = text(["# id type x y z radius parent", "1 1 0 0 0 1 -1", "2\t3\t0\t0\t2\t0.5\t1", "",
                "3 3 1 0 3 0 2", "4 3 -1 0 3 0.5 2 # tip"])
    swc_zero = text(["0 1 0 0 0 1 -1", "1 3 0 0 0 1 0", "2 3 0 0 2 1 1"])
    return {
        "surface_vtp": {"ascii.vtp": vtp(TETRA_V, polys, "ascii"),
                        "binary_zlib.vtp": vtp(TETRA_V, polys, "binary", True),
                        "raw_uint64.vtp": vtp(TETRA_V, polys, "raw", False, "<Q"),
                        "base64_zlib.vtp": vtp(TETRA_V, polys, "base64", True)},
        "surface_vtk": {"ascii.vtk": legacy_ascii, "binary.vtk": legacy_binary, "v51.vtk": legacy_51},
        "skeleton_swc": {"tree.swc": swc, "zero_based.swc": swc_zero},
        "skeleton_vtp": {"centerlines.vtp": vtp(TETRA_V, lines, "ascii", extra_point_data=radius),
                         "centerlines_zlib.vtp": vtp(TETRA_V, lines, "base64", True, extra_point_data=radius)},
    }


def hex_seeds():
    points = ["%g %g %g" % p for p in CUBE_V]
    medit = text(["MeshVersionFormatted 1", "Dimension 3", "Vertices", "8"] +
                 [p + " 0" for p in points] +
                 ["Triangles", "1", "1 2 3 0", "Corners", "1", "1", "Unknown", "2", "1 2", "3 4",
                  "Hexahedra", "1", " ".join(str(i + 1) for i in HEX) + " 7", "End"])
    vtk = text(["# vtk DataFile Version 3.0", "cube", "ASCII", "DATASET UNSTRUCTURED_GRID",
                "POINTS 8 double"] + points +
               ["CELLS 2 13", "8 " + " ".join(map(str, HEX)), "3 0 1 2", "CELL_TYPES 2", "12", "5",
                "CELL_DATA 2", "SCALARS a int 1", "LOOKUP_TABLE default", "1", "2"])
    vtk51 = text(["# vtk DataFile Version 5.1", "voxel", "ASCII", "DATASET UNSTRUCTURED_GRID",
                  "POINTS 8 float"] + points +
                 ["CELLS 2 8", "OFFSETS vtktypeint64", "0 8", "CONNECTIVITY vtktypeint64",
                  " ".join(str(i) for i in range(8)), "CELL_TYPES 1", "11"])
    vtu = text([
        '<?xml version="1.0"?>',
        '<!-- one hex -->',
        '<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">',
        '<UnstructuredGrid>', '<Piece NumberOfPoints="8" NumberOfCells="1">',
        '<PointData><DataArray type="Float64" Name="w" format="ascii">1 2 3 4 5 6 7 8'
        '</DataArray></PointData>',
        '<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">'] + points + [
        '</DataArray></Points>', '<Cells>',
        '<DataArray type="Int64" Name="connectivity" format="ascii">' +
        " ".join(map(str, HEX)) + '</DataArray>',
        '<DataArray type="Int64" Name="offsets" format="ascii">8</DataArray>',
        "<DataArray type='UInt8' Name='types' format='ascii'>12<InformationKey name='k'/>"
        "</DataArray>",
        '</Cells>', '</Piece>', '<Piece NumberOfPoints="0" NumberOfCells="0"/>',
        '</UnstructuredGrid>', '</VTKFile>'])
    tags = " ".join(str(i + 1) for i in HEX)
    msh41 = text(["$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$Entities", "0 0 0 1",
                  "1 0 0 0 1 1 1 0 0", "$EndEntities", "$Nodes", "1 8 1 8", "3 1 0 8"] +
                 [str(i + 1) for i in range(8)] + points +
                 ["$EndNodes", "$Elements", "2 2 1 2", "2 1 3 1", "1 1 2 3 4", "3 1 5 1",
                  "2 " + tags, "$EndElements"])
    msh22 = text(["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$Nodes", "8"] +
                 ["%d %s" % (i + 10, p) for i, p in enumerate(points)] +
                 ["$EndNodes", "$Elements", "2", "1 15 2 0 1 10",
                  "2 5 2 0 1 " + " ".join(str(i + 10) for i in HEX), "$EndElements",
                  "$ElementData", "1", "\"a\"", "$EndElementData"])
    vtu_binary = binary_vtu_seed()
    msh_binary = binary_msh_seed()
    inp = text(["** one hex", "*HEADING", "cube", "*NODE"] +
               ["%d, %s" % (i + 1, p.replace(" ", ", ")) for i, p in enumerate(points)] +
               ["*ELEMENT, TYPE=C3D8, ELSET=all", "1, " + ", ".join(str(i + 1) for i in HEX[:4]) + ",",
                ", ".join(str(i + 1) for i in HEX[4:]), "*NSET, NSET=wall", "1, 2, 3",
                "*SURFACE, NAME=wall, TYPE=ELEMENT", "1, S1"])
    return {
        "hex_inp": {"cube.inp": inp},
        "hex_mesh": {"cube.mesh": medit},
        "hex_vtk": {"classic.vtk": vtk, "offsets.vtk": vtk51},
        "hex_vtu": {"cube.vtu": vtu, "appended_zlib.vtu": vtu_binary},
        "hex_msh": {"v41.msh": msh41, "v22.msh": msh22, "v41_binary.msh": msh_binary},
    }


def main():
    corpus = os.path.join(HERE, "corpus")
    shutil.rmtree(corpus, ignore_errors=True)
    for seeds in (surface_seeds(), skeleton_seeds(), hex_seeds(), vessel_seeds()):
        for target, files in seeds.items():
            os.makedirs(os.path.join(corpus, target))
            for name, data in files.items():
                with open(os.path.join(corpus, target, name), "wb") as f:
                    f.write(data if isinstance(data, bytes) else data.encode())


main()
