/* lua_map.c — Lua binding of the conformal mapping room (mapping.h).
 *
 *   tdstrip.map(sec_or_points [, {method = "multi" | "lewis", n = 14,
 *       npts =, resample = true, tol = 1e-5, maxiter = 200, fallback = true,
 *       warm = Mapping}])  -> Mapping | nil, message
 *
 * sec_or_points: a Section (a whole section from hull:section(i) is clipped
 * at the calm waterline first) or points {{y, z}, ...}: y to starboard, z
 * DOWN from the calm waterline, from one waterline end round the keel to
 * the other (either direction).
 *
 * Mapping ("tdstrip.Mapping", holds the tds_mapping by value):
 *   m:coefficients()  {a, c_0, c_1, ..., c_{n-1}}: the scale a FIRST, then
 *                     c_k at index k + 2 (zeta = a (z + Σ c_k z^-k))
 *   m:contour(k)      k >= 2 points {{y, z}, ...} of the mapped curve r = 1,
 *                     from θ = -90° (the smaller-y waterline end) to +90°
 *   fields: a, n (coefficients used), requested_n, method ("multi" |
 *     "lewis", after any fallback), requested, rms, maxdev, testdev (m),
 *     iterations, converged (boolean), fallback ("none", or "fewer",
 *     "lewis", "clamped" joined by "+"), note (what happened, "" if
 *     nothing), npts, sigma, sigma_min, sigma_max (Lewis), area (m^2,
 *     (π/2) a² (1 - Σ k c_k²)), conformal (boolean)
 *
 * Misuse (bad option, unknown key, n out of range, npts < 2n + 3, not a
 * section) raises;
 * a contour that cannot be mapped (too few points, crossing itself, not
 * ending on the waterline, no area; a failed fit with fallback = false)
 * returns nil, message; a rejected fit (fallback = false) also returns
 * the rejected Mapping as a third value, to look at.
 */
#include <lauxlib.h>
#include <lua.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lua_conv.h"
#include "lua_tdstrip.h"
#include "mapping.h"
#include "section.h"

#define MAPPING_MT "tdstrip.Mapping"
#define WS_MT "tdstrip.map_scratch"

typedef struct {
  tds_mapping m;
} lmapping;

typedef struct {
  tds_map_ws *w;
} lws;

static int ws_gc(lua_State *L)
{
  lws *b = luaL_checkudata(L, 1, WS_MT);
  tds_map_ws_free(b->w);
  b->w = NULL;
  return 0;
}

static const tds_mapping *check_mapping(lua_State *L, int idx)
{
  return &((lmapping *)luaL_checkudata(L, idx, MAPPING_MT))->m;
}

static int optbool(lua_State *L, int idx, const char *key, int def)
{
  int t = lua_getfield(L, idx, key), v = def;
  if (t != LUA_TNIL) {
    if (t != LUA_TBOOLEAN)
      luaL_error(L, "field '%s': boolean expected, got %s", key, luaL_typename(L, -1));
    v = lua_toboolean(L, -1);
  }
  lua_pop(L, 1);
  return v;
}

static int l_map(lua_State *L)
{
  lua_settop(L, 2);
  /* 1. every argument checked first (may raise) */
  size_t np = 0;
  tds_pt *pts = tdslua_checkcontour(L, 1, &np); /* GC-owned scratch at index 3 */
  int opt = 2;
  if (lua_isnoneornil(L, opt)) {
    lua_newtable(L);
    lua_replace(L, opt);
  }
  luaL_checktype(L, opt, LUA_TTABLE);
  static const char *const keys[] = {"method", "n",        "npts",     "resample",
                                     "tol",    "maxiter",  "fallback", "warm", NULL};
  tdslua_checkkeys(L, opt, keys);
  int method = tdslua_optmethod(L, opt);
  tds_map_opts o;
  tds_map_opts_default(&o);
  lua_Integer nc = tdslua_optintfield(L, opt, "n", (lua_Integer)o.n);
  if (nc < 1 || nc > TDS_MAP_MAXC)
    return luaL_error(L, "field 'n': 1 .. %d coefficients expected, got %d", TDS_MAP_MAXC,
                      (int)nc);
  lua_Integer npts = tdslua_optintfield(L, opt, "npts", 0);
  if (npts < 0 || npts > 100000)
    return luaL_error(L, "field 'npts': 0 (automatic) .. 100000 expected, got %d", (int)npts);
  double tol = tdslua_optfield(L, opt, "tol", o.tol);
  if (!(tol > 0))
    return luaL_error(L, "field 'tol': a positive angle tolerance (rad) expected");
  lua_Integer maxiter = tdslua_optintfield(L, opt, "maxiter", o.maxiter);
  if (maxiter < 1 || maxiter > 100000)
    return luaL_error(L, "field 'maxiter': 1 .. 100000 expected, got %d", (int)maxiter);
  if (npts != 0 && npts < 2 * nc + 3)
    return luaL_error(L, "field 'npts': n = %d coefficients need at least 2n+3 = %d points",
                      (int)nc, (int)(2 * nc + 3));
  o.n = (size_t)nc;
  o.npts = (size_t)npts;
  o.tol = tol;
  o.maxiter = (int)maxiter;
  o.resample = optbool(L, opt, "resample", 1);
  o.fallback = optbool(L, opt, "fallback", 1);
  tds_mapping warm;
  int have_warm = 0;
  if (lua_getfield(L, opt, "warm") != LUA_TNIL) {
    lmapping *wm = luaL_testudata(L, -1, MAPPING_MT);
    if (!wm)
      return luaL_error(L, "field 'warm': Mapping expected, got %s", luaL_typename(L, -1));
    warm = wm->m;
    have_warm = 1;
  }
  lua_pop(L, 1);
  /* 2. scratch owned by the GC: the workspace */
  if (np < 3 && tdslua_tosection(L, 1)) {
    lua_pushnil(L);
    lua_pushstring(L, "map: the section does not reach below the waterline");
    return 2;
  }
  lws *box = lua_newuserdatauv(L, sizeof *box, 0);
  box->w = NULL;
  luaL_setmetatable(L, WS_MT);
  lmapping *ud = lua_newuserdatauv(L, sizeof *ud, 0); /* the result box, filled last */
  memset(ud, 0, sizeof *ud);
  luaL_setmetatable(L, MAPPING_MT);
  /* 3. the engine (never raises) */
  tds_error err;
  int st;
  if (method == TDS_MAP_LEWIS) {
    st = tds_map_lewis_pts(pts, np, &ud->m, &err);
  } else {
    size_t need = 3 * o.n + 6 > 2 * o.n + 3 ? 3 * o.n + 6 : 2 * o.n + 3;
    if (o.npts > need)
      need = o.npts;
    box->w = tds_map_ws_new(np > need ? np : need, o.n);
    if (!box->w)
      return luaL_error(L, "map: out of memory");
    st = tds_map_multi(pts, np, &o, have_warm ? &warm : NULL, box->w, &ud->m, &err);
  }
  if (st != TDS_OK) {
    lua_pushnil(L);
    lua_pushstring(L, err.msg[0] ? err.msg : tds_strerror(err.code));
    if (st == TDS_ENOCONV) { /* the rejected fit, for a look at it */
      lua_pushvalue(L, -3);
      return 3;
    }
    return 2;
  }
  return 1;
}

static int mapping_coefficients(lua_State *L)
{
  const tds_mapping *m = check_mapping(L, 1);
  lua_createtable(L, (int)m->nc + 1, 0);
  lua_pushnumber(L, m->a);
  lua_rawseti(L, -2, 1);
  for (size_t k = 0; k < m->nc; k++) {
    lua_pushnumber(L, m->c[k]);
    lua_rawseti(L, -2, (lua_Integer)k + 2);
  }
  return 1;
}

static int mapping_contour(lua_State *L)
{
  const tds_mapping *m = check_mapping(L, 1);
  lua_Integer k = luaL_optinteger(L, 2, 101);
  luaL_argcheck(L, k >= 2 && k <= 1000000, 2, "2 .. 1000000 points expected");
  lua_createtable(L, (int)k, 0);
  for (lua_Integer j = 0; j < k; j++) {
    double th = -TDS_PI / 2 + TDS_PI * (double)j / (double)(k - 1), y, z;
    tds_map_eval(m, 1, th, &y, &z, NULL, NULL);
    if (j == 0 || j == k - 1)
      z = 0; /* exactly on the waterline (it is, to rounding) */
    lua_createtable(L, 2, 0);
    lua_pushnumber(L, y);
    lua_rawseti(L, -2, 1);
    lua_pushnumber(L, z);
    lua_rawseti(L, -2, 2);
    lua_rawseti(L, -2, j + 1);
  }
  return 1;
}

static const char *method_name(int method)
{
  return method == TDS_MAP_LEWIS ? "lewis" : method == TDS_MAP_MULTI ? "multi" : "none";
}

static void fallback_name(int fb, char *buf, size_t len)
{
  buf[0] = 0;
  if (!fb) {
    snprintf(buf, len, "none");
    return;
  }
  const char *names[3] = {"fewer", "lewis", "clamped"};
  const int bits[3] = {TDS_MAP_FB_FEWER, TDS_MAP_FB_LEWIS, TDS_MAP_FB_CLAMPED};
  for (int i = 0; i < 3; i++)
    if (fb & bits[i]) {
      size_t l = strlen(buf);
      snprintf(buf + l, len - l, "%s%s", l ? "+" : "", names[i]);
    }
}

static int mapping_index(lua_State *L)
{
  const tds_mapping *m = check_mapping(L, 1);
  const char *k = luaL_checkstring(L, 2);
  if (!strcmp(k, "a"))
    lua_pushnumber(L, m->a);
  else if (!strcmp(k, "n"))
    lua_pushinteger(L, (lua_Integer)m->nc);
  else if (!strcmp(k, "requested_n"))
    lua_pushinteger(L, (lua_Integer)m->requested_nc);
  else if (!strcmp(k, "method"))
    lua_pushstring(L, method_name(m->method));
  else if (!strcmp(k, "requested"))
    lua_pushstring(L, method_name(m->requested));
  else if (!strcmp(k, "rms"))
    lua_pushnumber(L, m->rms);
  else if (!strcmp(k, "maxdev"))
    lua_pushnumber(L, m->maxdev);
  else if (!strcmp(k, "testdev"))
    lua_pushnumber(L, m->testdev);
  else if (!strcmp(k, "iterations"))
    lua_pushinteger(L, m->iterations);
  else if (!strcmp(k, "converged"))
    lua_pushboolean(L, m->converged);
  else if (!strcmp(k, "fallback")) {
    char buf[64];
    fallback_name(m->fallback, buf, sizeof buf);
    lua_pushstring(L, buf);
  } else if (!strcmp(k, "note"))
    lua_pushstring(L, m->note);
  else if (!strcmp(k, "npts"))
    lua_pushinteger(L, (lua_Integer)m->npts);
  else if (!strcmp(k, "sigma"))
    lua_pushnumber(L, m->sigma);
  else if (!strcmp(k, "sigma_min"))
    lua_pushnumber(L, m->sigma_min);
  else if (!strcmp(k, "sigma_max"))
    lua_pushnumber(L, m->sigma_max);
  else if (!strcmp(k, "area"))
    lua_pushnumber(L, tds_map_area(m));
  else if (!strcmp(k, "conformal"))
    lua_pushboolean(L, tds_map_conformal(m, 0));
  else if (!strcmp(k, "coefficients"))
    lua_pushcfunction(L, mapping_coefficients);
  else if (!strcmp(k, "contour"))
    lua_pushcfunction(L, mapping_contour);
  else
    lua_pushnil(L);
  return 1;
}

static int mapping_tostring(lua_State *L)
{
  const tds_mapping *m = check_mapping(L, 1);
  char fb[64], buf[512];
  fallback_name(m->fallback, fb, sizeof fb);
  if (m->method == TDS_MAP_LEWIS)
    snprintf(buf, sizeof buf,
             "Mapping: Lewis, a = %.6g m, c1 = %.5f, c3 = %.5f, sigma = %.4f (limits %.4f .. "
             "%.4f), rms %.2e m, maxdev %.2e m%s%s",
             m->a, m->c[1], m->c[3], m->sigma, m->sigma_min, m->sigma_max, m->rms, m->maxdev,
             m->note[0] ? "; " : "", m->note);
  else
    snprintf(buf, sizeof buf,
             "Mapping: multi-parameter, n = %zu, a = %.6g m, rms %.2e m, maxdev %.2e m, testdev "
             "%.2e m, %d iterations%s, %zu fitting points%s%s",
             m->nc, m->a, m->rms, m->maxdev, m->testdev, m->iterations,
             m->converged ? "" : " (not converged)", m->npts, m->note[0] ? "; " : "", m->note);
  lua_pushstring(L, buf);
  return 1;
}

static const luaL_Reg mapping_meta[] = {{"__index", mapping_index},
                                        {"__tostring", mapping_tostring},
                                        {NULL, NULL}};

void tdslua_open_map(lua_State *L)
{
  luaL_newmetatable(L, MAPPING_MT);
  luaL_setfuncs(L, mapping_meta, 0);
  lua_pop(L, 1);
  luaL_newmetatable(L, WS_MT);
  lua_pushcfunction(L, ws_gc);
  lua_setfield(L, -2, "__gc");
  lua_pop(L, 1);
  lua_pushcfunction(L, l_map);
  lua_setfield(L, -2, "map");
}
