# stack-depth.awk: worst-case stack depth from GCC's call graphs (-fcallgraph-info=su, *.ci files).
#
#   awk -v targets=embedded/stack-targets.txt -f embedded/stack-depth.awk build/cortex-m0plus/lib/*.ci ...
#
# Each function's frame (bytes, from -fstack-usage) plus the deepest of its callees, summed along the
# deepest chain from a root. GCC records a call through a function pointer only as a call to
# "__indirect_call"; the targets file says, for each function that makes one, which functions the
# pointer can hold (or that it is the application's, `outside`), so an indirect call costs the
# deepest of those. Roots: the public entry points (lux_ followed by a letter) and the functions
# the targets file names as roots. The file must be complete, or the result is no bound: every
# indirect call needs a line, every pattern must match a function, and every function that nothing
# calls directly must be a root or a listed target; what is missing is reported under `errors`
# (and the exit status is 1). Recursion (direct, or through pointers) is reported too.
# Output: lines "key value" (depth, root, chain, bounded, errors, recursion, dynamic, outside,
# external, max_frame), read by report.sh.
function field(s, key,    i, r) {
    i = index(s, key ": \"")
    if (i == 0) return ""
    r = substr(s, i + length(key) + 3)
    return substr(r, 1, index(r, "\"") - 1)
}
BEGIN {
    if (targets == "") { print "errors no targets file (-v targets=FILE)"; exit 1 }
    nt = 0
    while ((getline line < targets) > 0) {
        if (line ~ /^[ \t]*(#|$)/) continue
        n = split(line, w, /[ \t]+/)
        if (w[2] == "outside") { outside[w[1]] = 1; continue }
        if (w[1] == "frame") { asm_frame[w[2]] = w[3] + 0; continue }
        if (w[1] == "calls") { na++; asm_src[na] = w[2]; asm_dst[na] = w[3]; continue }
        nt++; t_caller[nt] = w[1]; t_pat[nt] = w[2]; t_hits[nt] = 0
        has_line[w[1]] = 1
    }
    close(targets)
}
/^node:/ {
    t = field($0, "title"); l = field($0, "label")
    if (match(l, /[0-9]+ bytes \([a-z,]+\)/)) {
        s = substr(l, RSTART, RLENGTH)
        split(s, a, " ")
        frame[t] = a[1] + 0
        defined[t] = 1
        if (s ~ /dynamic/ && s !~ /bounded/) dynamic[t] = 1
    } else if (!(t in frame)) {
        frame[t] = 0
    }
    if (t in asm_frame) { frame[t] = asm_frame[t]; asm_seen[t] = 1 }
    next
}
/^edge:/ {
    s = field($0, "sourcename"); d = field($0, "targetname")
    key = s SUBSEP d
    if (!(key in edge)) { edge[key] = 1; ncallee[s]++; callee[s, ncallee[s]] = d }
    if (d != "__indirect_call") called[d] = 1
    else indirect[s] = 1
    next
}
function add_error(msg) { errors = errors (errors == "" ? "" : "; ") msg }
# deepest function the pointer of `f` can hold (its callee of most depth in tchild[f])
function indirect_depth(f,    i, g, d, best, bg) {
    best = 0; bg = ""
    for (i = 1; i <= nt; i++) {
        if (t_caller[i] != f) continue
        for (g in defined)
            if (g ~ t_pat[i]) {
                d = depth(g)
                if (d > best || bg == "") { best = d; bg = g }
            }
    }
    tchild[f] = bg
    return best
}
function depth(f,    i, c, d, best, bc) {
    if (f in memo) return memo[f]
    if (f in onpath) { recursion = recursion " " f; return 0 }
    onpath[f] = 1
    best = 0; bc = ""
    for (i = 1; i <= ncallee[f]; i++) {
        c = callee[f, i]
        d = c == "__indirect_call" ? indirect_depth(f) : depth(c)
        if (d > best) { best = d; bc = c }
    }
    delete onpath[f]
    next_of[f] = bc
    memo[f] = frame[f] + best
    return memo[f]
}
function chain(f,    s, n) {
    s = ""; n = 0
    while (f != "" && n < 64) {
        s = s (s == "" ? "" : " -> ") f "(" frame[f] ")"
        if (next_of[f] == "__indirect_call") { s = s " -> (indirect)"; f = tchild[f] }
        else f = next_of[f]
        n++
    }
    return s
}
END {
    if (errors != "") { print "errors " errors; exit 1 }
    # the calls that assembly makes (GCC's graph cannot see them)
    for (i = 1; i <= na; i++) {
        if (!(asm_src[i] in defined) || !(asm_dst[i] in defined)) {
            add_error("calls line " asm_src[i] " -> " asm_dst[i] " names no function")
            continue
        }
        key = asm_src[i] SUBSEP asm_dst[i]
        if (!(key in edge)) { edge[key] = 1; ncallee[asm_src[i]]++; callee[asm_src[i], ncallee[asm_src[i]]] = asm_dst[i] }
        called[asm_dst[i]] = 1
    }
    # the table: complete for this build
    for (f in indirect)
        if (!(f in has_line) && !(f in outside)) add_error("indirect call in " f " has no line in " targets)
    for (i = 1; i <= nt; i++) {
        if (t_caller[i] == "root") continue
        if (!(t_caller[i] in indirect) && (t_caller[i] in defined))
            add_error(t_caller[i] " makes no indirect call (a stale line)")
    }
    for (g in defined) {
        hit = 0
        for (i = 1; i <= nt; i++)
            if (g ~ t_pat[i]) { t_hits[i]++; hit = 1; if (t_caller[i] == "root") root_fn[g] = 1 }
        if (!hit && !(g in called) && g !~ /^lux_[a-z]/)
            add_error(g " is called by nothing directly: a pointer target missing from " targets "?")
    }
    for (i = 1; i <= nt; i++)
        if (!t_hits[i]) add_error("pattern for " t_caller[i] " matches no function: " t_pat[i])
    for (f in asm_frame)
        if (!(f in asm_seen)) add_error("frame line for " f " matches no function")
    recursion = ""
    top = -1; root = ""
    for (f in defined)
        if (f ~ /^lux_[a-z]/ || (f in root_fn)) {
            d = depth(f)
            if (d > top) { top = d; root = f }
        }
    if (top < 0) top = 0
    print "depth " top
    print "root " root
    print "chain " chain(root)
    print "bounded " (errors == "" && recursion == "" ? "yes" : "no")
    print "errors " (errors == "" ? "none" : errors)
    print "recursion " (recursion == "" ? "none" : recursion)
    dyn = ""; for (f in dynamic) dyn = dyn " " f
    print "dynamic " (dyn == "" ? "none" : dyn)
    out = ""; for (f in outside) if (f in indirect) out = out " " f
    print "outside " (out == "" ? "none" : out)
    miss = ""; for (f in frame) if (!(f in defined) && f != "__indirect_call") miss = miss " " f
    print "external " (miss == "" ? "none" : miss)
    maxf = 0; maxn = ""
    for (f in defined) if (frame[f] > maxf) { maxf = frame[f]; maxn = f }
    print "max_frame " maxf " " maxn
    if (errors != "" || recursion != "") exit 1
}
