# Turns fixtures/points/MD_MODE.csv and fixtures/golden/MD_MODE.csv (written by the Pascal
# reference) into C initialisers for the freestanding test, which has no file system:
#
#   awk -v md=piap120 -v mdi=0 -v mode=rtran -v stride=10 -f gen_cases.awk POINTS GOLDEN
#
# mode vtran/rtran: one fw_case per kept row: every failing row, and every stride-th
# succeeding one (the hosted golden tests run them all). mode all: every pose, with its
# solutions (fw_all_case, fw_all_sol). A kin outside int8 becomes 0, which gives code 8 as the
# int8 argument cannot hold it (the C harness maps it the same way). NaN and infinities
# become FW_NAN / FW_INF. The two files must list the same ids in the same order.
BEGIN { FS = "," }
function num(x, l) {
    l = tolower(x)
    if (l == "nan") return "FW_NAN"
    if (l == "inf" || l == "+inf") return "FW_INF"
    if (l == "-inf") return "(-FW_INF)"
    if (x !~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/) { print "gen_cases.awk: " FILENAME ": bad number " x > "/dev/stderr"; bad = 1; exit 1 }
    return x
}
function kin(x) { return (x + 0 >= -128 && x + 0 <= 127 && x ~ /^-?[0-9]+$/) ? x : 0 }
function list(a, from, n,   s, i) {
    s = ""
    for (i = 0; i < n; i++) s = s (i ? ", " : "") num(a[from + i])
    return "{" s "}"
}
FNR == 1 { file++; next }
file == 1 { np++; pid[np] = $1; pline[np] = $0; next }
file == 2 && mode != "all" {
    ng++
    if ($1 != pid[ng]) { print "gen_cases.awk: " FILENAME ": row " ng ": id " $1 ", points have " pid[ng] > "/dev/stderr"; bad = 1; exit 1 }
    n = NF - 3
    split(pline[ng], p, ",")
    if ($2 != 0 || (ng - 1) % stride == 0) {
        split($0, g, ",")
        printf "    {\"%s\", %d, %d, %d, %d, %s, %s, %s},\n", $1, mdi, kin(p[2]), $2, n,
            list(p, 3, n), list(p, 3 + n, n), list(g, 4, n)
        kept++
    }
    next
}
file == 2 && mode == "all" {
    # id,trans_err,count,k,cfg,mk1..mkn; one row per solution (one row when count is 0).
    if ($1 != last) {
        ni++
        if ($1 != pid[ni]) { print "gen_cases.awk: " FILENAME ": pose " ni ": id " $1 ", points have " pid[ni] > "/dev/stderr"; bad = 1; exit 1 }
        last = $1
        n = NF - 5
        split(pline[ni], p, ",")
        printf "    {\"%s\", %d, %d, %d, %d, %d, %d, %s, %s},\n", $1, mdi, kin(p[2]), $2, n, $3,
            sols, list(p, 3, n), list(p, 3 + n, n) > (out_poses)
        kept++
    }
    if ($3 > 0) {
        split($0, g, ",")
        printf "    {%d, %s},\n", $5, list(g, 6, n) > (out_sols)
        sols++
    }
    next
}
END {
    if (bad) exit 1
    if (mode != "all" && ng != np) { print "gen_cases.awk: " md "_" mode ": " np " points, " ng " golden rows" > "/dev/stderr"; exit 1 }
    if (mode == "all" && ni != np) { print "gen_cases.awk: " md "_all: " np " points, " ni " golden poses" > "/dev/stderr"; exit 1 }
}
