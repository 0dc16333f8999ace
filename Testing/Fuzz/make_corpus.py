#!/usr/bin/env python3
"""Writes the fuzzers' seed corpus (Testing/Fuzz/corpus/): small valid files of each format,
laid out as the reader tests write them (Testing/IO/ReadersTest.cxx), and a few broken ones.
Run once; the files are committed, with every input a fuzzer found to fail (crash-*) and
the inputs of the first 30-minute runs that added coverage (named by their SHA-1, merged
with `<target> -merge=1 corpus/<kind> <scratch>`).

    python3 Testing/Fuzz/make_corpus.py
"""
import gzip
import io
import os
import struct
import tarfile

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def write(kind, name, data):
    os.makedirs(os.path.join(HERE, kind), exist_ok=True)
    with open(os.path.join(HERE, kind, name), "wb") as f:
        f.write(data)


def den(x, y, z, densities, big=False):
    e = ">" if big else "<"
    head = struct.pack(e + "h", 1)
    for _ in range(3):  # orig, extr, map: min, max, len
        head += struct.pack(e + "9h", 0, 0, 0, x - 1, y - 1, z - 1, x, y, z)
    head += struct.pack(e + "h", 0) + struct.pack(e + "i", x * y * z)
    return head + densities


def plist(dtype, dims, spacing):
    return ("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<plist version=\"1.0\">\n<dict>\n"
            "<key>matrix</key>\n<dict>\n<key>dtype</key>\n<string>%s</string>\n"
            "<key>filename</key>\n<string>matrix.dat</string>\n<key>shape</key>\n<array>\n"
            "<integer>%d</integer>\n<integer>%d</integer>\n<integer>%d</integer>\n</array>\n"
            "</dict>\n<key>spacing</key>\n<array>\n<real>%g</real>\n<real>%g</real>\n"
            "<real>%g</real>\n</array>\n</dict>\n</plist>\n"
            % (dtype, dims[2], dims[1], dims[0], spacing[0], spacing[1], spacing[2])).encode()


def inv3(members):
    raw = io.BytesIO()
    with tarfile.open(fileobj=raw, mode="w", format=tarfile.USTAR_FORMAT) as tar:
        for name, data in members:
            info = tarfile.TarInfo(name)
            info.size = len(data)
            tar.addfile(info, io.BytesIO(data))
    return gzip.compress(raw.getvalue(), mtime=0)


def dicom_slice(columns, rows, pixels):
    """A minimal DICOM Part 10 slice, explicit VR little endian, 8-bit (ReadersTest's layout)."""
    def element(group, tag, vr, value):
        if len(value) % 2:
            value += b"\0" if vr in (b"UI", b"OB", b"OW") else b" "
        head = struct.pack("<HH", group, tag) + vr
        if vr in (b"OB", b"OW"):
            return head + struct.pack("<HI", 0, len(value)) + value
        return head + struct.pack("<H", len(value)) + value
    meta = (element(2, 2, b"UI", b"1.2.840.10008.5.1.4.1.1.2")
            + element(2, 3, b"UI", b"1.2.3.4") + element(2, 0x10, b"UI", b"1.2.840.10008.1.2.1"))
    out = b"\0" * 128 + b"DICM" + element(2, 0, b"UL", struct.pack("<I", len(meta))) + meta
    out += element(8, 0x60, b"CS", b"CT") + element(0x20, 0x13, b"IS", b"1")
    out += element(0x28, 2, b"US", struct.pack("<H", 1))
    out += element(0x28, 0x10, b"US", struct.pack("<H", rows))
    out += element(0x28, 0x11, b"US", struct.pack("<H", columns))
    out += element(0x28, 0x100, b"US", struct.pack("<H", 8))
    return out + element(0x7FE0, 0x10, b"OB", pixels[:rows * columns])


def main():
    cube = bytes((i * 7) % 251 for i in range(6 * 5 * 4))
    write("den", "little.den", den(6, 5, 4, cube))
    write("den", "big.den", den(6, 5, 4, cube, big=True))
    write("den", "truncated.den", den(6, 5, 4, cube)[:-10])

    matrix = b"".join(struct.pack("<h", (i * 37) % 2000 - 1000) for i in range(6 * 5 * 4))
    write("inv3", "project.inv3", inv3([("tmp/main.plist", plist("int16", (6, 5, 4), (1, 1, 2))),
                                        ("tmp/matrix.dat", matrix)]))
    write("inv3", "uint8.inv3", inv3([("p/main.plist", plist("uint8", (6, 5, 4), (0.5, 0.5, 1))),
                                      ("p/matrix.dat", cube)]))
    write("inv3", "no-matrix.inv3", inv3([("tmp/main.plist", plist("int16", (6, 5, 4), (1, 1, 1)))]))

    # The header checks' input: the first byte picks the format (FuzzHeaderChecks.cxx).
    mhd = (b"ObjectType = Image\nNDims = 3\nDimSize = 6 5 4\nElementType = MET_UCHAR\n"
           b"ElementDataFile = LOCAL\n" + cube)
    write("headers", "local.mhd", b"m" + mhd)
    write("headers", "compressed.mhd", b"m" + mhd.replace(b"ElementType", b"CompressedData = True\n"
                                                           b"CompressedDataSize = 40\nElementType"))
    nii = bytearray(352)
    struct.pack_into("<i", nii, 0, 348)
    struct.pack_into("<8h", nii, 40, 3, 6, 5, 4, 1, 1, 1, 1)
    struct.pack_into("<hh", nii, 70, 2, 8)
    struct.pack_into("<8f", nii, 76, 1, 1, 1, 1, 1, 1, 1, 1)
    struct.pack_into("<f", nii, 108, 352.0)
    nii[344:348] = b"n+1\0"
    write("headers", "volume.nii", b"n" + bytes(nii) + cube)
    write("headers", "slice.dcm", b"d" + dicom_slice(6, 5, cube))
    write("headers", "image.vti", b"v" + b'<?xml version="1.0"?>\n<VTKFile type="ImageData">'
          b'<ImageData WholeExtent="0 1 0 1 0 1"><Piece Extent="0 1 0 1 0 1"><PointData>'
          b'<DataArray type="UInt8" Name="a" format="ascii">1 2 3 4 5 6 7 8</DataArray>'
          b"</PointData></Piece></ImageData></VTKFile>\n")
    nrrd = b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 6 5 4\nencoding: raw\n\n" + cube
    write("headers", "attached.nrrd", b"r" + nrrd)


if __name__ == "__main__":
    main()
