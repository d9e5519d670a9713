-- tests/lua/test_wetted.lua — Lua API of the wetted-hull room (hull:wetted,
-- hull:gz, sec:flags).  Run by tests/run.lua (globals check, TEST_DIR).  The
-- geometry itself is proven in tests/test_wetted.c; here: the binding's units
-- (m, degrees), conventions, closed forms through the API, and its errors.

local root = TEST_DIR .. "/.."
local box = tdstrip.load_hull(root .. "/hulls/box.hull")
local s60 = tdstrip.load_hull(root .. "/hulls/series60.hull")
local L, B, D, T, KG = 20.6, 5.3, 3.7, 1.85, 1.6
local hG = KG - T -- calm water at x3 = h_G in the body frame (G 0.25 m above it)

-- upright: 21 Sections, numbered FP .. AP, B x T rectangles
local secs, info = box:wetted()
check.eq("lua-wetted-100", #secs, 21, "21 sections")
check.eq("lua-wetted-101", #info, 21, "21 info rows")
check.truthy("lua-wetted-102", tostring(secs[1]):find("Section 1", 1, true), tostring(secs[1]))
check.eq("lua-wetted-103", secs[21]:index(), 21, "numbered 1 (FP) .. 21 (AP)")
check.rel("lua-wetted-104", secs[1]:x(), L / 2, 1e-12, "section 1 at the FP, m forward of midship")
check.rel("lua-wetted-105", secs[11]:props().area, B * T, 1e-12, "upright box: A = B T")
local pts = secs[11]:points()
check.eq("lua-wetted-106", pts[1][2], 0, "first point on the calm water")
check.truthy("lua-wetted-107", pts[1][1] < 0 and pts[#pts][1] > 0, "from the port intercept to starboard")
check.eq("lua-wetted-108", #secs[11]:flags(), 0, "upright: no flags")
check.rel("lua-wetted-109", info[11].area, secs[11]:props().area, 1e-14, "info.area = sec:props().area in calm water")

-- heel in degrees, rotation about G: the wall-sided rectangle's immersed area
-- is B (KG - h_G / cos(heel)) while the waterline cuts both sides
for k, heel in ipairs({13.7, -21}) do
  local s, inf = box:wetted{roll = heel}
  local want = B * (KG - hG / math.cos(math.rad(heel)))
  check.rel("lua-wetted-11" .. k, inf[7].area, want, 1e-12,
    ("heel %g deg about G: A = B (KG - h_G / cos)"):format(heel))
end
local s50, i50 = box:wetted{roll = 50}
check.truthy("lua-wetted-120", s50[11]:flags().deck_wet and i50[11].flags.deck_wet,
  "heel 50 deg: deck edge under -> flag deck_wet (sec:flags() and info.flags)")
check.eq("lua-wetted-121", s50[11]:flags()[1], "deck_wet", "flags() lists names")

-- out of the water and sunk
local dry = box:wetted{heave = -4}
check.truthy("lua-wetted-130", dry[5]:flags().dry and #dry[5] == 0 and #dry[5]:points() == 0,
  "lifted 4 m: dry, no points")
local sunk, isunk = box:wetted{heave = 10}
check.truthy("lua-wetted-131", sunk[5]:flags().submerged, "sunk 10 m: submerged")
check.rel("lua-wetted-132", isunk[5].area, B * D, 1e-12, "sunk: whole B x D")

-- wave: head seas (heading 180 deg), wave length 2 L, t = 0: eta(x1) =
-- eta0 cos(K x1) (crest at G at t = 0), a level surface across each section
local K, eta0 = math.pi / L, 0.23
local ws, wi = box:wetted{wave = {amplitude = eta0, length = 2 * L, heading = 180, t = 0}}
local worst = 0
for i = 1, 21 do
  local want = B * (T + eta0 * math.cos(K * wi[i].x1))
  worst = math.max(worst, math.abs(wi[i].area - want) / (B * T))
end
check.abs("lua-wetted-140", worst, 0, 1e-12, "head seas: A = B (T + eta0 cos(K x1)) on every section")
check.truthy("lua-wetted-141", ws[3]:flags().wave, "wave-clipped sections carry 'wave'")
-- same wave given by omega = sqrt(g K), a quarter period later:
-- eta = eta0 cos(pi/2 + K x1) = -eta0 sin(K x1)
local omega = math.sqrt(9.81 * K)
local _, wq = box:wetted{wave = {amplitude = eta0, omega = omega, heading = 180, t = math.pi / (2 * omega)}}
check.rel("lua-wetted-142", wq[4].area, B * (T - eta0 * math.sin(K * wq[4].x1)), 1e-12,
  "omega = sqrt(g K), t = T_w/4: eta = -eta0 sin(K x1)")
-- beam seas, hydro = true: the hydrodynamic contours end on z = 0
local hs, hi = box:wetted{roll = 5, hydro = true, wave = {amplitude = 0.2, length = 9, heading = 90, t = 0.4}}
local hp = hs[9]:points()
check.truthy("lua-wetted-143", hp[1][2] == 0 and hp[#hp][2] == 0 and hi[9].hydro_angle ~= 0,
  ("hydro contour on z = 0, turned %.3f deg"):format(hi[9].hydro_angle))

-- Series 60 at 20 deg heel, as Table B.1 (section 10: B 0.4629, T 0.2248, A 0.07431)
local _, si = s60:wetted{roll = 20}
check.rel("lua-wetted-150", si[10].beam, 0.4629, 0.01, "Series 60 section 10 at 20 deg: beam (Table B.1)")
check.rel("lua-wetted-151", si[10].area, 0.07431, 0.03, "Series 60 section 10 at 20 deg: area (Table B.1, 1.3 % fairing diff)")

-- diagonals = true: the quads' diagonal points too (the triangle mesh's exact
-- cut).  Upright the planes lie on rings (no diagonal is crossed): the same
-- sections; at roll 10 pitch 2 yaw 3 about twice the points, the areas within
-- 1e-3 of the largest section's of each other (measured 1.1e-4;
-- tests/test_wetted.c's wetted-chord-* compare both with a finer mesh)
do
  local att = {roll = 10, pitch = 2, yaw = 3}
  local s0, i0 = s60:wetted(att)
  att.diagonals = true
  local s1, i1 = s60:wetted(att)
  local n0, n1, worst, amax = 0, 0, 0, 0
  for i = 1, 21 do
    n0, n1 = n0 + #s0[i], n1 + #s1[i]
    worst, amax = math.max(worst, math.abs(i0[i].area - i1[i].area)), math.max(amax, i1[i].area)
  end
  check.truthy("lua-wetted-170", n1 > 1.6 * n0, ("points %d with diagonals, %d without"):format(n1, n0))
  check.abs("lua-wetted-171", worst / amax, 0, 1e-3, "areas with and without the diagonal points")
  local u0 = s60:wetted{heave = 0.001}
  local u1 = s60:wetted{heave = 0.001, diagonals = true}
  local same = true
  for i = 1, 21 do same = same and #u0[i] == #u1[i] and u0[i]:props().area == u1[i]:props().area end
  check.truthy("lua-wetted-172", same, "upright: the same sections with or without diagonals")
end

-- GZ: wall-sided box up to deck-edge immersion (34.9 deg)
local KB, BM = T / 2, B * B / (12 * T)
local GM = KB + BM - KG
local rows = box:gz{heel = {0, 10, 20, 30}}
local werr = 0
for _, r in ipairs(rows) do
  local p = math.rad(r.heel)
  werr = math.max(werr, math.abs(r.gz - math.sin(p) * (GM + 0.5 * BM * math.tan(p) ^ 2)))
end
check.abs("lua-wetted-160", werr, 0, 1e-8, "box GZ = sin(phi) (GM + BM tan^2(phi) / 2), heel in degrees")
check.rel("lua-wetted-161", rows[3].sinkage, hG * (1 - math.cos(math.rad(20))), 1e-8,
  "box sinkage = h_G (1 - cos heel), m (+ down)")
check.abs("lua-wetted-162", rows[3].trim, 0, 1e-9, "box: no trim (deg)")
local def = s60:gz()
check.eq("lua-wetted-163", #def, 13, "default heels 0, 5, ..., 60")
check.rel("lua-wetted-164", def[13].heel, 60, 1e-12, "last default heel 60 deg")
local nt = s60:gz{heel = {20}, free_trim = false}
check.eq("lua-wetted-165", nt[1].trim, 0, "free_trim = false: trim held at 0")

-- errors
check.errors("lua-wetted-200", function() box:wetted{rol = 3} end, "rol", "unknown key raises")
check.errors("lua-wetted-201", function() box:wetted{wave = {length = 3}} end, "amplitude", "wave needs amplitude")
check.errors("lua-wetted-202", function() box:wetted{wave = {amplitude = 1, length = 3, omega = 2}} end,
  "exactly one", "omega and length both given")
check.errors("lua-wetted-203", function() box:wetted{wave = {amplitude = -1, length = 3}} end,
  "amplitude must be", "negative amplitude")
check.errors("lua-wetted-204", function() box:wetted{roll = 0 / 0} end, "finite", "NaN roll")
check.errors("lua-wetted-205", function() box:gz{heel = {}} end, "at least one", "empty heel list")
check.errors("lua-wetted-206", function() box:gz{heel = {10, "x"}} end, "heel%[2%]", "non-number heel")
check.errors("lua-wetted-207", function() tdstrip.load_hull(root .. "/hulls/box.hull").wetted(1) end,
  "Hull expected", "not a hull")
