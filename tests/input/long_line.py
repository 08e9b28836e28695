"""Write long.prm: one 'set' line of 150,018 characters, beyond the stated
limit of 100,000."""
with open("long.prm", "w") as f:
    f.write("subsection Scene\n")
    f.write("  set Body force = " + "0+" * 75000 + "0, 0\n")
    f.write("end\n")
