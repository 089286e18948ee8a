# Sourced by the tile recipes: tiles W H TX TY prints the X,Y,W,H of each
# of the TX x TY tiles of a W x H image, row by row (their sizes differ by
# a pixel at most where TX or TY does not divide the image).
tiles() {
    j=0
    while [ "$j" -lt "$4" ]; do
        i=0
        while [ "$i" -lt "$3" ]; do
            x0=$(($1 * i / $3)) x1=$(($1 * (i + 1) / $3)) y0=$(($2 * j / $4)) y1=$(($2 * (j + 1) / $4))
            echo "$x0,$y0,$((x1 - x0)),$((y1 - y0))"
            i=$((i + 1))
        done
        j=$((j + 1))
    done
}
