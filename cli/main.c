/* raytrace-cli: renders a scene file (or the embedded seed scene) to PPM/PFM
 * frames of an orbiting camera, and compares images. See --help, and
 * output.h for how frames are written and how signals stop a render.
 *
 * Exit status: 0 success, 1 runtime failure (I/O, memory), 2 usage error or
 * scene error. Everything is checked (arguments, scene, output paths) before
 * the first frame is rendered, so those errors never leave a file behind. */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "raytrace.h"
#include "seed_scene.h"
#include "compare.h"
#include "escape.h"
#include "options.h"
#include "output.h"
#include "progress.h"
#include "stitch.h"

#define RT_CLI_SEED_NAME "seed.scene (embedded)"
/* The scene "-" is read from standard input, and called this in messages. */
#define RT_CLI_STDIN_NAME "<stdin>"

static int usage_error(const char *msg)
{
    fprintf(stderr, "raytrace-cli: %s\nTry 'raytrace-cli --help' for more information.\n", msg);
    return 2;
}

/* Flushes what --help or --version printed: 0, or 1 with a message. */
static int stdout_done(void)
{
    if (fflush(stdout) == 0 && !ferror(stdout))
        return 0;
    fprintf(stderr, "raytrace-cli: writing to stdout: %s\n", errno ? strerror(errno) : "write error");
    return 1;
}

/* Everything a render run holds, so one function can release it. */
typedef struct render_run {
    const rt_cli_options *o;
    rt_scene *scene;
    rt_render_job job; /* the scene file's, then the command line's on top */
    char *path;      /* the current frame's output path */
    size_t path_size;
    rt_cli_file_id scene_id;
    int have_scene_id;
    rt_render_stats total;
    double seconds;
} render_run;

static void run_free(render_run *r)
{
    rt_scene_destroy(r->scene);
    free(r->path);
}

static bool scene_is_stdin(const render_run *r)
{
    return r->o->scene && strcmp(r->o->scene, "-") == 0;
}

/* The name of the scene in messages. */
static const char *scene_name(const render_run *r)
{
    if (!r->o->scene)
        return RT_CLI_SEED_NAME;
    return scene_is_stdin(r) ? RT_CLI_STDIN_NAME : r->o->scene;
}

/* The scene must be a readable file that is not a directory (or "-"). */
static int check_scene(render_run *r)
{
    const char *path = r->o->scene;
    char shown[RT_CLI_PATH_MAX + 64];
    FILE *f;
    if (!path || scene_is_stdin(r))
        return 0;
    rt_cli_escape(path, shown, sizeof shown);
    if (rt_cli_is_directory(path)) {
        fprintf(stderr, "raytrace-cli: %s: is a directory, not a scene file\n", shown);
        return 2;
    }
    if ((f = rt_file_open(path, "rb")) == NULL) {
        fprintf(stderr, "raytrace-cli: %s: %s\n", shown, strerror(errno));
        return 2;
    }
    fclose(f);
    r->have_scene_id = rt_cli_file_identify(path, &r->scene_id);
    return 0;
}

/* Writes frame k's output path into r->path. */
static void frame_path(render_run *r, int k)
{
    if (rt_cli_output_is_pattern(r->o))
        rt_cli_pattern_format(r->o->output, k, r->path, r->path_size);
    else
        memcpy(r->path, r->o->output, r->path_size);
}

/* Checks frame k's output path (a usage error if it cannot be written). */
static int check_output(render_run *r, int k)
{
    char err[RT_CLI_PATH_MAX + 512];
    frame_path(r, k);
    if (rt_cli_output_check(r->path, r->have_scene_id ? &r->scene_id : NULL, err, sizeof err) != 0)
        return usage_error(err);
    return 0;
}

/* Checks the output paths before anything is rendered: the first and the
 * last frame's of the range (the last has the longest name), so a
 * directory or name that cannot be written stops the run at once; every
 * other frame's path is checked just before that frame is rendered (a
 * billion frames are not all looked at first). */
static int check_outputs(render_run *r)
{
    int rc;
    /* the last frame number has the most digits */
    r->path_size = rt_cli_output_is_pattern(r->o) ? rt_cli_pattern_length(r->o->output, r->o->frames - 1) + 1
                                                 : strlen(r->o->output) + 1;
    if (r->path_size > RT_CLI_PATH_MAX + 1)
        return usage_error("output path too long");
    if ((r->path = malloc(r->path_size)) == NULL) {
        fprintf(stderr, "raytrace-cli: %s\n", rt_status_string(RT_ERR_NO_MEMORY));
        return 1;
    }
    if ((rc = check_output(r, r->o->first_frame)) != 0)
        return rc;
    return r->o->last_frame > r->o->first_frame ? check_output(r, r->o->last_frame) : 0;
}

static int load_scene(render_run *r)
{
    rt_error e;
    rt_status st;
    char msg[sizeof e.file + sizeof e.message + 64], shown[sizeof e.file], file[sizeof e.file];
    rt_load_options lo;
    memset(&e, 0, sizeof e);
    memset(&lo, 0, sizeof lo);
    lo.cancel = rt_cli_cancel;
    lo.max_bytes = r->o->max_input; /* 0: the library's default */
    if (scene_is_stdin(r))
        st = rt_scene_load_stream(stdin, RT_CLI_STDIN_NAME, &lo, &r->scene, &r->job, &e);
    else if (r->o->scene)
        st = rt_scene_load_with(r->o->scene, &lo, &r->scene, &r->job, &e);
    else
        st = rt_scene_parse(rt_cli_seed_scene, RT_CLI_SEED_NAME, &r->scene, &r->job, &e);
    if (st == RT_OK) {
        size_t dropped = rt_scene_dropped_faces(r->scene);
        if (dropped && !r->o->quiet) {
            rt_cli_escape(scene_name(r), shown, sizeof shown);
            fprintf(stderr, "raytrace-cli: %s: %lu mesh face%s with no area dropped\n", shown, (unsigned long)dropped,
                    dropped == 1 ? "" : "s");
        }
        return 0;
    }
    r->scene = NULL;
    if (st == RT_ERR_CANCELLED)
        return 1; /* the caller sees the signal */
    rt_cli_escape(scene_name(r), shown, sizeof shown);
    if (st == RT_ERR_NO_MEMORY) {
        fprintf(stderr, "raytrace-cli: %s: %s\n", shown, rt_status_string(st));
        return 1;
    }
    if (st == RT_ERR_INPUT_TOO_LARGE) {
        fprintf(stderr, "raytrace-cli: %s: larger than the input limit of %lu bytes (--max-input)\n", shown,
                (unsigned long)(lo.max_bytes ? lo.max_bytes : RT_SCENE_MAX_BYTES));
        return 2;
    }
    /* the file name as given, escaped like the tokens in the message */
    rt_cli_escape(e.file, file, sizeof file);
    memcpy(e.file, file, sizeof e.file);
    rt_error_format(&e, msg, sizeof msg);
    if (e.file[0] == '\0' && e.message[0] == '\0')
        snprintf(msg, sizeof msg, "%s: %s", shown, rt_status_string(st));
    fprintf(stderr, "%s\n", msg);
    return 2;
}

/* The command line's render settings over the scene file's. */
static int render_options(render_run *r)
{
    const rt_cli_options *o = r->o;
    rt_render_options *ro = &r->job.options;
    rt_status st;
    if (o->width > 0)
        ro->width = o->width;
    if (o->height > 0)
        ro->height = o->height;
    if (o->spp > 0)
        ro->spp = o->spp;
    if (o->have_seed)
        ro->seed = (uint32_t)o->seed;
    if (o->depth >= 0)
        ro->max_depth = o->depth;
    if (o->fresnel >= 0)
        ro->fresnel = (rt_fresnel_mode)o->fresnel;
    if (o->encoding >= 0)
        r->job.encoding = (rt_encoding)o->encoding;
    if (o->aa >= 0)
        ro->aa = (rt_aa_mode)o->aa;
    if (o->aa_depth >= 0)
        ro->aa_depth = o->aa_depth;
    if (o->have_aa_threshold)
        ro->aa_threshold = (rt_real)o->aa_threshold;
    if (o->have_cutoff)
        ro->cutoff = (rt_real)o->cutoff;
    if (o->have_crop) {
        ro->region.x = o->crop[0], ro->region.y = o->crop[1];
        ro->region.width = o->crop[2], ro->region.height = o->crop[3];
    }
    ro->progress = NULL;
    ro->progress_ud = NULL;
    ro->cancel = rt_cli_cancel;
    ro->cancel_ud = NULL;
    if ((st = rt_render_options_check(ro)) != RT_OK) {
        char msg[160];
        if (st == RT_ERR_TOO_LARGE)
            snprintf(msg, sizeof msg, "a %d x %d image is too large (at most %ld pixels)",
                     ro->width, ro->height, (long)RT_IMAGE_MAX_PIXELS);
        else if (o->have_crop && (ro->region.x + ro->region.width > ro->width ||
                                  ro->region.y + ro->region.height > ro->height))
            snprintf(msg, sizeof msg, "--crop %d,%d,%d,%d: not inside the %d x %d image", o->crop[0], o->crop[1],
                     o->crop[2], o->crop[3], ro->width, ro->height);
        else
            snprintf(msg, sizeof msg, "invalid render settings: %s", rt_status_string(st));
        return usage_error(msg);
    }
    return 0;
}

/* --stats: the whole run (all frames) on stdout, one "name: value" a line. */
static int stats_print(const render_run *r, const rt_render_options *ro)
{
    const rt_render_stats *s = &r->total;
    uint64_t rays = s->primary_rays + s->shadow_rays + s->reflected_rays + s->refracted_rays, tests = 0;
    int i;
    printf("frames: %d\nwidth: %d\nheight: %d\nspp: %d\nmax_depth: %d\n",
           r->o->last_frame - r->o->first_frame + 1, ro->region.width ? ro->region.width : ro->width,
           ro->region.height ? ro->region.height : ro->height, ro->spp, ro->max_depth);
    printf("aa: %s\ncutoff: %g\n", ro->aa == RT_AA_ADAPTIVE ? "adaptive" : "stratified",
           (double)ro->cutoff);
    printf("primary_rays: %" PRIu64 "\n", s->primary_rays);
    printf("shadow_rays: %" PRIu64 "\n", s->shadow_rays);
    printf("reflected_rays: %" PRIu64 "\n", s->reflected_rays);
    printf("refracted_rays: %" PRIu64 "\n", s->refracted_rays);
    printf("total_rays: %" PRIu64 "\n", rays);
    for (i = 0; i < RT_SHAPE_KIND_COUNT; i++) {
        const char *kind = rt_shape_kind_name((rt_shape_kind)i);
        printf("%s_tests: %" PRIu64 "\n", kind, s->tests[i]);
        printf("%s_hits: %" PRIu64 "\n", kind, s->hits[i]);
        tests += s->tests[i];
    }
    printf("nodes_visited: %" PRIu64 "\n", s->nodes_visited);
    printf("nodes_per_ray: %.2f\n", rays ? (double)s->nodes_visited / (double)rays : 0.0);
    printf("tests_per_ray: %.2f\n",
           rays ? (double)tests / (double)rays : 0.0);
    printf("shadow_skipped_facing: %" PRIu64 "\n", s->shadow_skipped_facing);
    printf("shadow_skipped_dark: %" PRIu64 "\n", s->shadow_skipped_dark);
    printf("shadow_skipped_material: %" PRIu64 "\n", s->shadow_skipped_material);
    printf("deepest_recursion: %d\n", s->deepest);
    printf("cutoff_branches: %" PRIu64 "\n", s->cutoff_branches);
    printf("render_seconds: %.6f\n", r->seconds);
    printf("rays_per_second: %.0f\n", r->seconds > 0 ? (double)rays / r->seconds : 0.0);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "raytrace-cli: writing to stdout: %s\n", strerror(errno));
        return 1;
    }
    return 0;
}

/* Stops after a signal: nothing of the unfinished frame is left. */
static int interrupted(render_run *r, int frame)
{
    if (!r->o->quiet)
        fprintf(stderr, "raytrace-cli: interrupted by %s; frame %d and later not written\n",
                rt_cli_signal_name(rt_cli_signal_pending()), frame);
    run_free(r);
    return rt_cli_signal_die();
}

/* Renders and writes frame k; 0 on success, else the exit status (-1 for a
 * signal). */
static int render_frame(render_run *r, rt_real dt, int k)
{
    const rt_cli_options *o = r->o;
    rt_render_job job = r->job;
    rt_render_options *ro = &job.options;
    rt_cli_progress prog;
    rt_render_stats fs;
    rt_image img;
    rt_status st;
    rt_cli_write_result wr;
    char err[RT_CLI_PATH_MAX + 512];
    double t0;
    bool shown = !o->quiet && rt_cli_is_terminal(2);
    memset(&fs, 0, sizeof fs);
    /* from the initial camera each time, so frames do not accumulate
     * rounding; frame 0 is the scene file's camera exactly */
    if (k > 0)
        rt_camera_animate(&job.camera, (rt_real)k * dt);
    rt_cli_progress_begin(&prog, shown, k, o->frames, ro->region.width ? ro->region.width : ro->width, ro->spp,
                          &fs);
    ro->progress = rt_cli_progress_update;
    ro->progress_ud = &prog;
    t0 = rt_cli_now();
    /* counted only when shown: a render without statistics counts nothing */
    st = rt_render(r->scene, &job, &img, o->stats || shown ? &fs : NULL);
    r->seconds += rt_cli_now() - t0;
    rt_cli_progress_end(&prog);
    if (st == RT_ERR_CANCELLED)
        return -1;
    if (st != RT_OK) {
        fprintf(stderr, "raytrace-cli: rendering frame %d: %s\n", k, rt_status_string(st));
        return 1;
    }
    rt_render_stats_add(&r->total, &fs);
    frame_path(r, k);
    wr = rt_cli_output_write(&img, r->path, o->format, job.encoding, err, sizeof err);
    rt_image_free(&img);
    if (wr == RT_CLI_WRITE_INTERRUPTED)
        return -1;
    if (wr != RT_CLI_WRITE_OK) {
        fprintf(stderr, "raytrace-cli: %s\n", err);
        return 1;
    }
    return 0;
}

static int render_all(const rt_cli_options *o)
{
    render_run r;
    rt_real dt;
    int rc, k;
    memset(&r, 0, sizeof r);
    r.o = o;
    /* from here on a signal stops the run cleanly */
    rt_cli_signals_install();
    if ((rc = check_scene(&r)) != 0 || (rc = check_outputs(&r)) != 0 ||
        (rc = load_scene(&r)) != 0 || (rc = render_options(&r)) != 0) {
        if (rt_cli_signal_pending())
            return interrupted(&r, 0);
        run_free(&r);
        return rc;
    }
    dt = o->have_dt ? (rt_real)o->dt : 2 * RT_PI / (rt_real)o->frames;
    for (k = o->first_frame; k <= o->last_frame; k++) {
        if (rt_cli_signal_pending())
            return interrupted(&r, k);
        if (k > o->first_frame && k < o->last_frame && (rc = check_output(&r, k)) != 0) {
            run_free(&r);
            return rc;
        }
        rc = render_frame(&r, dt, k);
        if (rc < 0)
            return interrupted(&r, k);
        if (rc > 0) {
            run_free(&r);
            return rc;
        }
    }
    rc = o->stats ? stats_print(&r, &r.job.options) : 0;
    run_free(&r);
    return rc;
}

int main(int argc, char **argv)
{
    rt_cli_options o;
    char err[512];
    rt_cli_binary_stdio();
    if (!rt_cli_utf8_args(&argc, &argv)) {
        fputs("raytrace-cli: cannot read the command line as UTF-8\n", stderr);
        return 2;
    }
    if (rt_cli_parse_args(argc, argv, &o, err, sizeof err) != 0)
        return usage_error(err);
    switch (o.mode) {
    case RT_CLI_HELP:
        fputs(rt_cli_help_text(0), stdout);
        fputs(rt_cli_help_text(1), stdout);
        return stdout_done();
    case RT_CLI_VERSION:
        printf("raytrace-cli %s (library %s, rt_real = %s)\n", RT_VERSION_STRING, rt_version(), RT_REAL_NAME);
        return stdout_done();
    case RT_CLI_COMPARE:
        return rt_cli_compare(&o);
    case RT_CLI_STITCH:
        return rt_cli_stitch(&o);
    case RT_CLI_RENDER:
        break;
    }
    return render_all(&o);
}
