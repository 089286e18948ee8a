/* A one-line progress bar per frame:
 *   frame 2/3 [##########..........]  240/480 rows   3.1 Mrays/s    0:04 left */
#include <stdio.h>
#include "output.h"
#include "platform.h"
#include "progress.h"

#define RT_CLI_BAR_WIDTH 20

void rt_cli_progress_begin(rt_cli_progress *p, int show, int frame, int frames, int width, int spp,
                           const rt_render_stats *stats)
{
    p->show = show;
    p->frame = frame;
    p->frames = frames;
    p->width = width;
    p->spp = spp;
    p->stats = stats;
    p->start = p->last_draw = rt_cli_now();
    p->drawn = 0;
}

/* Every ray the render has traced so far; rt_render fills its stats as it
 * goes, and if it ever stops doing so the primary rays are a lower bound. */
static double rays_so_far(const rt_cli_progress *p, int rows_done)
{
    double primary = (double)rows_done * (double)p->width * (double)p->spp, all = 0;
    if (p->stats)
        all = (double)p->stats->primary_rays + (double)p->stats->shadow_rays +
              (double)p->stats->reflected_rays + (double)p->stats->refracted_rays;
    return all > primary ? all : primary;
}

static void progress_draw(rt_cli_progress *p, int rows_done, int rows_total, double now)
{
    char bar[RT_CLI_BAR_WIDTH + 1];
    double elapsed = now - p->start, rate = 0, left = 0;
    int i, filled = rows_total > 0 ? (int)((long)rows_done * RT_CLI_BAR_WIDTH / rows_total) : 0;
    long secs;
    for (i = 0; i < RT_CLI_BAR_WIDTH; i++)
        bar[i] = i < filled ? '#' : '.';
    bar[RT_CLI_BAR_WIDTH] = '\0';
    if (elapsed > 0)
        rate = rays_so_far(p, rows_done) / elapsed;
    if (rows_done > 0)
        left = elapsed * (double)(rows_total - rows_done) / (double)rows_done;
    secs = (long)(left + 0.5);
    fprintf(stderr, "\rframe %d/%d [%s] %5d/%d rows %7.2f Mrays/s %4ld:%02ld left", p->frame + 1,
            p->frames, bar, rows_done, rows_total, rate * 1e-6, secs / 60, secs % 60);
    fflush(stderr);
    p->drawn = 1;
    p->last_draw = now;
}

int rt_cli_progress_update(void *ud, int rows_done, int rows_total)
{
    rt_cli_progress *p = ud;
    if (rt_cli_signal_pending())
        return 1;
    if (p->show) {
        double now = rt_cli_now();
        if (rows_done == rows_total || now - p->last_draw >= 0.1 || !p->drawn)
            progress_draw(p, rows_done, rows_total, now);
    }
    return 0;
}

void rt_cli_progress_end(rt_cli_progress *p)
{
    if (p->show && p->drawn) {
        fputc('\n', stderr);
        fflush(stderr);
    }
    p->drawn = 0;
}
