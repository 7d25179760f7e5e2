# stack-depth.awk: worst-case stack depth from GCC's call graphs (-fcallgraph-info=su, *.ci files).
#
#   awk -f embedded/stack-depth.awk build/cortex-m0plus/lib/*.ci build/cortex-m0plus/lib/*/*.ci
#
# Each function's frame (bytes, from -fstack-usage) plus the deepest of its callees, summed along the
# deepest chain. Indirect calls (function pointers) cannot be followed by the compiler; they are
# bounded here by the deepest function that could be a pointer target: any function nobody calls
# directly that is not a public entry point (lux_ followed by a letter). That bound is iterated
# (pointer targets may call through pointers again) until it stops changing; if it keeps growing,
# recursion through pointers is possible and is reported. Direct recursion is reported too.
# Output: lines "key value" (depth, chain, root, unbounded, dynamic, missing), read by report.sh.
function field(s, key,    i, r) {
    i = index(s, key ": \"")
    if (i == 0) return ""
    r = substr(s, i + length(key) + 3)
    return substr(r, 1, index(r, "\"") - 1)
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
    next
}
/^edge:/ {
    s = field($0, "sourcename"); d = field($0, "targetname")
    key = s SUBSEP d
    if (!(key in edge)) { edge[key] = 1; ncallee[s]++; callee[s, ncallee[s]] = d }
    if (d != "__indirect_call") called[d] = 1
    next
}
# depth(f) with indirect calls bounded by `ind`; memo per round; cycles flagged.
function depth(f,    i, c, d, best, bc) {
    if (f == "__indirect_call") { via[f] = ind_via; return ind }
    if (f in memo) return memo[f]
    if (f in onpath) { recursion = recursion " " f; return 0 }
    onpath[f] = 1
    best = 0; bc = ""
    for (i = 1; i <= ncallee[f]; i++) {
        c = callee[f, i]
        d = depth(c)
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
        if (f == "__indirect_call") { s = s " -> (indirect) " ind_via_chain; break }
        s = s (s == "" ? "" : " -> ") f "(" frame[f] ")"
        f = next_of[f]; n++
    }
    return s
}
END {
    ind = 0; ind_via = ""; unbounded = 0
    for (round = 1; round <= 8; round++) {
        delete memo; recursion = ""
        best = -1; bestf = ""
        for (f in defined)
            if (!(f in called) && f !~ /^lux_[a-z]/) {
                d = depth(f)
                if (d > best) { best = d; bestf = f }
            }
        if (best < 0) best = 0
        if (best == ind) break
        ind = best; ind_via = bestf
        ind_via_chain = chain(bestf)
    }
    if (round > 8) unbounded = 1
    delete memo
    top = -1; root = ""
    for (f in defined)
        if (f ~ /^lux_[a-z]/) {
            d = depth(f)
            if (d > top) { top = d; root = f }
        }
    if (top < 0) top = 0
    print "depth " top
    print "root " root
    print "chain " chain(root)
    print "indirect_bound " ind
    print "unbounded " unbounded
    print "recursion " (recursion == "" ? "none" : recursion)
    dyn = ""; for (f in dynamic) dyn = dyn " " f
    print "dynamic " (dyn == "" ? "none" : dyn)
    miss = ""; for (f in frame) if (!(f in defined) && f != "__indirect_call") miss = miss " " f
    print "external " (miss == "" ? "none" : miss)
    maxf = 0; maxn = ""
    for (f in defined) if (frame[f] > maxf) { maxf = frame[f]; maxn = f }
    print "max_frame " maxf " " maxn
}
