#!/bin/sh
# tests/oracle/osmesa_gallery.sh DIR - `make gallery`: every example scene
# (scenes/*.scene) drawn by fixlight (`host_sim render`) and by OSMesa
# (build/osmesa_render), and |fixlight - OSMesa| x 32 (edge mask in dark
# grey), as PNG files in DIR with DIR/index.html, a caption per scene with
# the per-pixel figures of build/osmesa_image. As in the image test
# (tests/oracle/test_osmesa_image.sh), scenes with flat or per-pixel shading or
# RGB565 are compared as Gouraud RGB888 copies; for them the gallery also
# shows fixlight's frame as the scene is written (not compared).
# Needs netpbm (pnmtopng; sh tools/install-deps.sh). The output depends
# only on the sources: regenerate it with `make gallery`.
LC_ALL=C
export LC_ALL
B=${BUILD:-build}
DIR=${1:-docs/gallery}
OUT=$B/gallery_work
AMP=32

. tests/oracle/osmesa_image_lib.sh

command -v pnmtopng >/dev/null 2>&1 || {
    echo "gallery: pnmtopng missing (netpbm): sh tools/install-deps.sh" >&2
    exit 1
}
mkdir -p "$OUT" "$DIR" || exit 1
drv=$("$OR" scenes/matte_sphere.scene -o "$OUT/driver.ppm" --driver) || exit 1
drv=${drv#OSMesa driver: }

png() { pnmtopng -compression 9 "$1" >"$2.tmp" 2>/dev/null && mv "$2.tmp" "$2"; }

H=$DIR/index.html.tmp
cat >"$H" <<HEAD
<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>fixlight vs OSMesa: example scenes</title>
<style>
body { font-family: sans-serif; max-width: 70em; margin: 1em auto; padding: 0 1em; }
figure { margin: 1.5em 0; }
figure img { margin-right: 0.5em; vertical-align: top; image-rendering: pixelated; }
figcaption { font-size: 90%; }
.l { display: inline-block; text-align: center; font-size: 85%; }
code { font-size: 95%; }
</style>
</head>
<body>
<h1>fixlight vs OSMesa: the example scenes</h1>
<p>Each scene of <code>scenes/</code> drawn by fixlight's band renderer
(<code>host_sim render</code>, integer only) and by Mesa's fixed-function
OpenGL (<code>build/osmesa_render</code>: the same Q16.16 mesh, camera, model
matrix and eye-space lights, per-vertex Gouraud shading, depth test, culling as
the scene says, RGB888), and their per-channel difference |fixlight &minus;
OSMesa| &times; $AMP (black = equal; one step of 1/255 shows as 32/255).
Dark grey marks the edge mask (1 pixel around silhouettes, open boundaries,
creases and near-plane cuts, where the two rasterisers may give a pixel to
different triangles); the figures are over the unmasked pixels, in 1/255.
OSMesa driver: $drv.
OSMesa lights per vertex only, so scenes written with flat or per-pixel
shading or RGB565 are compared as Gouraud RGB888 copies; their own frame is
shown as well. How the mask and the budget work, and the known differences:
<a href="../osmesa-differences.md">docs/osmesa-differences.md</a>.
Regenerate with <code>make gallery</code>; the same comparison with a budget
runs in <code>make test</code> (<code>tests/oracle/test_osmesa_image.sh</code>).</p>
HEAD

for s in scenes/*.scene; do
    n=$(basename "$s" .scene)
    sh_=$(shading_of "$s")
    compare "$n" "$s" "" "" --diff "$OUT/$n.diff.ppm" --amp $AMP --html
    if [ $CMP_RC -ne 0 ]; then
        echo "gallery: $n: $CMP_LINE" >&2
        exit 1
    fi
    echo "$CMP_LINE" | sed -n 1p
    cap=$(echo "$CMP_LINE" | sed -n 's/^HTML //p')
    png "$OUT/$n.fixlight.ppm" "$DIR/$n-fixlight.png" &&
        png "$OUT/$n.osmesa.ppm" "$DIR/$n-osmesa.png" &&
        png "$OUT/$n.diff.ppm" "$DIR/$n-diff.png" || exit 1
    own=
    if [ "$sh_" != gouraud ]; then
        "$HS" render "$s" -o "$OUT/$n.own.ppm" && png "$OUT/$n.own.ppm" "$DIR/$n-scene.png" || exit 1
        own="<span class=\"l\"><img src=\"$n-scene.png\" alt=\"$n as written, fixlight\"><br>as written ($sh_), fixlight</span>"
    else
        rm -f "$DIR/$n-scene.png"
    fi
    # the scene's leading comment, without "Render:" how-to lines
    desc=$(sed -n '/^#/!q; s/^# *//p' "$s" | grep -v '^Render:\|^build/\|^(Lights are' |
        tr '\n' ' ' | sed 's/&/\&amp;/g; s/</\&lt;/g; s/ *$//')
    cat >>"$H" <<FIG
<figure id="$n">
<span class="l"><img src="$n-fixlight.png" alt="$n, fixlight"><br>fixlight</span>
<span class="l"><img src="$n-osmesa.png" alt="$n, OSMesa"><br>OSMesa</span>
<span class="l"><img src="$n-diff.png" alt="$n, difference x $AMP"><br>|difference| &times; $AMP</span>
$own
<figcaption><b><code>scenes/$n.scene</code></b> ($sh_${own:+; compared as gouraud rgb888}): $desc<br>
$cap.</figcaption>
</figure>
FIG
done
echo "</body>" >>"$H"
echo "</html>" >>"$H"
mv "$H" "$DIR/index.html"
echo "gallery: $DIR/index.html ($(ls "$DIR"/*.png | wc -l) PNG files, $(du -ck "$DIR"/*.png | tail -n 1 | cut -f1) KiB)"
