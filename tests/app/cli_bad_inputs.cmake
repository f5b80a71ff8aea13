# Every bad input gives exit code 2 and a one-line message that names the file or option and the problem.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/empty.stl "")
file(WRITE ${WORK}/typo.toml "[hull]\nunit = \"mm\"\n\n[condition]\ndraught = 0.2\n")
file(WRITE ${WORK}/wrongtype.toml "[condition]\nkg = \"high\"\n")
file(WRITE ${WORK}/range.toml "[condition]\nheel = 95.0\n")
file(WRITE ${WORK}/nofacets.stl "solid x\nendsolid x\n")
file(WRITE ${WORK}/garbage.obj "this is no mesh\n")
file(WRITE ${WORK}/nan.stl "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex nan 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid x\n")
# A unit cube lying at z = 5..6: it never reaches the waterline at a draft of 1 m.
file(WRITE ${WORK}/high.obj "v 0 0 5\nv 1 0 5\nv 0 1 5\nv 1 1 5\nv 0 0 6\nv 1 0 6\nv 0 1 6\nv 1 1 6\nf 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n")

# Two zero-area triangles (collinear points, a repeated vertex): nothing of a hull is left.
file(WRITE ${WORK}/degenerate.stl "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 2 0 0\n  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid x\n")
# A 3 m by 0.4 m by 0.3 m box written in millimetres: read as metres it is 3 km long.
file(WRITE ${WORK}/box_mm.obj "v 0 -200 0\nv 3000 -200 0\nv 0 200 0\nv 3000 200 0\nv 0 -200 300\nv 3000 -200 300\nv 0 200 300\nv 3000 200 300\nf 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n")
# Experiment records: time going back at line 4; a time column under another name.
file(WRITE ${WORK}/backwards.csv "t,roll\n0,0.1\n0.1,0.05\n0.05,0.0\n0.2,-0.05\n")

include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

expect_bad(missing_file "missing.stl: no such file" hydrostatics --hull ${WORK}/missing.stl --draft 1)
expect_bad(empty_file "empty.stl: the file is empty" hydrostatics --hull ${WORK}/empty.stl --draft 1)
expect_bad(no_triangles "nofacets.stl: " hydrostatics --hull ${WORK}/nofacets.stl --draft 1)
expect_bad(not_a_mesh "garbage.obj: " hydrostatics --hull ${WORK}/garbage.obj --draft 1)
expect_bad(nan_vertex "nan.stl: .*(non-finite|cannot read)" hydrostatics --hull ${WORK}/nan.stl --draft 1)
expect_bad(above_water "high.obj.*does not reach below the waterline" hydrostatics --hull ${WORK}/high.obj --draft 1)
expect_bad(above_water_slice "high.obj.*does not reach below the waterline" slice --hull ${WORK}/high.obj --draft 1)
expect_bad(bad_unit "--unit: hull.unit = 'furlong' is not one of: m, cm, mm, ft, in" hydrostatics --hull ${WORK}/high.obj --unit furlong --draft 1)
expect_bad(bad_axis "--forward: hull.forward = 'sideways' is not one of" hydrostatics --hull ${WORK}/high.obj --forward sideways --draft 5.5)
expect_bad(same_axes "--up: the up axis" hydrostatics --hull ${WORK}/high.obj --forward +z --draft 5.5)
expect_bad(bad_keel "--bilge-keel: 'x' is not a number" slice --bilge-keel 1,2,x,0.1)
expect_bad(keel_outside "bilge_keel: the hull has no wetted section" slice --bilge-keel 4,5,0.01,0.002)
expect_bad(unknown_option "--frobnicate" hydrostatics --frobnicate)
expect_bad(bad_stations "--stations" slice --stations 0)
expect_bad(bad_gz "--gz" hydrostatics --gz 0:x:10)
expect_bad(no_command "" )
expect_bad(case_unknown_key "typo.toml:5: unknown key 'condition.draught' \\(did you mean 'condition.draft'\\?\\)" report ${WORK}/typo.toml --out ${WORK}/o)
expect_bad(case_wrong_type "wrongtype.toml:2: condition.kg: expected a number, got a string" hydrostatics ${WORK}/wrongtype.toml)
expect_bad(case_out_of_range "range.toml:2: condition.heel = 95 is out of range \\[-89, 89\\] deg" hydrostatics ${WORK}/range.toml)
expect_bad(case_missing "nothere.toml: no such case file" hydrostatics ${WORK}/nothere.toml)
expect_bad(set_unknown "--set: unknown key 'condition.kgg'" hydrostatics --set condition.kgg=1)
expect_bad(flag_not_number "--kg: condition.kg: expected a number or none, got 'tall'" hydrostatics --kg tall)
expect_bad(offset_size "hull.offset: needs three values" hydrostatics --hull ${WORK}/high.obj --offset 1,2 --draft 5.5)
expect_bad(draft_and_mass "give the draft or the mass, not both" hydrostatics --hull ${WORK}/high.obj --draft 5.5 --mass 100 --kg 1)
# Meshes: all triangles degenerate; absurd size for the unit (run checks the length).
expect_bad(degenerate_mesh "degenerate.stl: the mesh has no triangles" hydrostatics --hull ${WORK}/degenerate.stl --draft 1)
expect_bad(absurd_units "hull.unit: '.*box_mm.obj' is 3000 m long with hull.unit = m .*is the unit right"
           run --set hull.file=${WORK}/box_mm.obj --set condition.draft=150 --set condition.kg=100 --out ${WORK}/o)
# A hull that does not float at the given mass (the embedded default hull displaces 0.21 m^3 at most).
expect_bad(does_not_float "the hull cannot displace 1 m\\^3: fully immersed it displaces 0.2" run --set condition.mass=1000 --out ${WORK}/o)
# Experiment CSV: a missing column, time that does not increase (file, line, column).
expect_bad(csv_missing_column "backwards.csv: no column 'time' \\(the header has: t, roll\\)"
           analyze decay ${WORK}/backwards.csv --time-column time --roll-column roll)
expect_bad(csv_time_backwards "backwards.csv:4: column 't': time 0.05 does not increase \\(previous 0.1\\)"
           analyze decay ${WORK}/backwards.csv --time-column t --roll-column roll)
