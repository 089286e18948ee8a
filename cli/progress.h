/* The per-frame progress bar on stderr, and the render's progress callback
 * (which also polls for a stop signal, so it is installed even when the bar
 * is not shown). */
#ifndef RT_CLI_PROGRESS_H
#define RT_CLI_PROGRESS_H

#include "platform.h"
#include "raytrace.h"

typedef struct rt_cli_progress {
    int show;                     /* draw the bar (stderr is a terminal, no -q) */
    int frame, frames;            /* frame number from 0, of frames */
    int width, spp;               /* for a ray count if stats are not live */
    const rt_render_stats *stats; /* the render's counters (may be NULL) */
    double start, last_draw;      /* rt_cli_now() times */
    int drawn;                    /* something is on the line */
} rt_cli_progress;

/* Starts the bar of one frame. */
void rt_cli_progress_begin(rt_cli_progress *p, int show, int frame, int frames, int width, int spp,
                           const rt_render_stats *stats);

/* The rt_progress_fn: redraws at most ten times a second and returns
 * non-zero (cancelling the render) once a stop signal has arrived. */
int rt_cli_progress_update(void *ud, int rows_done, int rows_total);

/* Ends the frame's line, so each frame keeps its final bar. */
void rt_cli_progress_end(rt_cli_progress *p);

#endif
