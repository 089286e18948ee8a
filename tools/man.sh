#!/bin/sh
# man.sh cli HELP | api INCLUDE_DIR: prints a man page (man(7) macros) made
# from the text it documents, so that there is no copy to drift:
#   cli HELP          raytrace-cli(1) from the output of raytrace-cli --help
#                     (the file HELP): its usage lines, the paragraphs before
#                     the options, each option (an indented line starting
#                     with -, its description continued on lines indented
#                     further), and the paragraphs after them;
#   api INCLUDE_DIR   raytrace(3) from the headers: raytrace.h's comment, then
#                     for each header it includes, that header's opening
#                     comment and its RT_API declarations.
# VERSION and DATE (from the environment: the date of the sources, as
# YYYY-MM-DD) go into the page's footer. POSIX sh, awk.
set -eu
: "${VERSION:?}"
DATE=${DATE:-}

# roff-safe text: backslashes first, then hyphens as minus signs (so that
# options copy as typed), and a leading period or quote made literal
escape='
function esc(s) {
    gsub(/\\/, "\\e", s)
    gsub(/-/, "\\-", s)
    if (s ~ /^[.'"'"']/) s = "\\&" s
    return s
}'

case ${1:-} in
cli)
    awk -v version="$VERSION" -v date="$DATE" "$escape"'
    function tag(s,    n, w, i, out, sep, comma) {  # "-o, --output PATH" with fonts
        n = split(s, w, " ")
        out = ""
        sep = ""
        for (i = 1; i <= n; i++) {
            comma = sub(/,$/, "", w[i])
            out = out sep (w[i] ~ /^-/ ? "\\fB" : "\\fI") esc(w[i]) "\\fR"
            sep = comma ? ", " : " "
        }
        return out
    }
    function flush() {
        if (para == "") return
        if (!fresh) print ".PP"
        print para
        para = ""
        fresh = 0
    }
    BEGIN {
        print ".TH RAYTRACE\\-CLI 1 \"" date "\" \"raytrace " version "\" \"User Commands\""
        print ".SH NAME"
        print "raytrace\\-cli \\- render scene files with the raytrace library"
        state = "usage"
    }
    state == "usage" {
        if ($0 == "") { print ".fi"; print ".SH DESCRIPTION"; fresh = 1; state = "text"; next }
        line = $0
        sub(/^Usage: /, "", line); sub(/^ +/, "", line)
        if (!started) { print ".SH SYNOPSIS"; print ".nf"; started = 1 }
        print esc(line)
        next
    }
    /^(  |      )-/ && state != "after" {
        if (state == "text") { flush(); print ".SH OPTIONS"; state = "options" }
        fresh = 0
        line = $0; sub(/^ +/, "", line)
        if (match(line, /   */)) { t = substr(line, 1, RSTART - 1); d = substr(line, RSTART + RLENGTH) }
        else { t = line; d = "" }
        print ".TP"
        print tag(t)
        if (d != "") print esc(d)
        next
    }
    state == "options" && /^       / { line = $0; sub(/^ +/, "", line); print esc(line); next }
    state == "options" { state = "after" }
    $0 == "" { flush(); next }
    {
        if (state == "after" && para == "" && $0 ~ /^Exit status:/) { print ".SH EXIT STATUS"; fresh = 1 }
        else if (state == "after" && para == "" && !notes) { print ".SH NOTES"; notes = 1; fresh = 1 }
        para = para (para == "" ? "" : "\n") esc($0)
    }
    END {
        flush()
        print ".SH SEE ALSO"
        print ".BR raytrace (3)"
    }' "$2"
    ;;
api)
    inc=$2
    # comment FILE: the text of FILE's opening comment, one line each
    comment() {
        awk 'NR == 1 && !/^\/\*/ { exit }
             { line = $0; done = sub(/ *\*\/.*$/, "", line)
               sub(/^\/\* ?/, "", line); sub(/^ \* ?/, "", line); sub(/^ \*$/, "", line)
               print line; if (done) exit }' "$1"
    }
    # para: comment lines as roff: a blank line starts a paragraph, an
    # indented line (a list item) breaks the line
    para() {
        awk "$escape"'
            $0 == "" { print ".PP"; next }
            /^ / { print ".br"; sub(/^ +/, ""); print esc($0); next }
            { print esc($0) }'
    }
    echo ".TH RAYTRACE 3 \"$DATE\" \"raytrace $VERSION\" \"Library Functions Manual\""
    echo ".SH NAME"
    echo "raytrace \\- a portable, single\\-threaded CPU ray tracer in C99"
    echo ".SH SYNOPSIS"
    echo ".nf"
    echo ".B #include <raytrace.h>"
    echo ".PP"
    echo "cc \\-std=c99 prog.c \$(pkg\\-config \\-\\-cflags \\-\\-libs raytrace)"
    echo ".fi"
    echo ".SH DESCRIPTION"
    comment "$inc/raytrace.h" | para
    echo ".PP"
    echo "The headers, in the order raytrace.h includes them, each with its own"
    echo "account and the functions it declares:"
    for h in $(sed -n 's/^#include "\(raytrace\/[a-z0-9_]*\.h\)"$/\1/p' "$inc/raytrace.h"); do
        echo ".SS <$h>"
        comment "$inc/$h" | para
        # the RT_API declarations, each to its semicolon, RT_API dropped
        awk "$escape"'
            /^RT_API / { on = 1; sub(/^RT_API /, "") }
            on { sub(/^ +/, "    "); out = out esc($0) "\n"; if ($0 ~ /;/) on = 0 }
            END { if (out != "") printf ".PP\n.nf\n%s.fi\n", out }' "$inc/$h"
    done
    echo ".SH SEE ALSO"
    echo ".BR raytrace\\-cli (1)"
    ;;
*)
    echo "usage: man.sh cli HELP | api INCLUDE_DIR" >&2
    exit 2
    ;;
esac
