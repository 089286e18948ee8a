#!/bin/sh
# embed.sh NAME < file > header: the file's bytes as `static const char NAME[]`,
# one escaped string literal per line, so the text is reproduced byte for byte.
name=$1
printf 'static const char %s[] =\n' "$name"
od -An -v -t o1 | tr -s ' \n' '  ' | awk '
{ for (i = 1; i <= NF; i++) { line = line "\\" $i; n++; if ($i == "012" || n == 32) { print "    \"" line "\""; line = ""; n = 0 } } }
END { if (line != "") print "    \"" line "\""; }'
printf '    ;\n'
