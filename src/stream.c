/* The stream tracer (stream_internal.h). */
#include <string.h>
#include "alloc_internal.h"
#include "scene_internal.h"
#include "stream_internal.h"

/* One ray of a level: the ray, its hit and shading, the radiance of its
 * branches (La or a recursive trace when decided, else written by the
 * branch's own node), and where its own radiance goes. */
struct rti_stream_node {
    rt_ray ray;
    rt_real weight;
    rt_hit hit;
    rti_shade shade;
    rt_vec3 branch[RTI_MAX_BRANCHES];
    uint32_t parent; /* node in the level above */
    int slot;        /* branch of the parent it is */
    bool found;      /* the ray hit something */
};

/* A shadow ray queued: the ray, how far the light is, the term it adds to
 * its node's shading if nothing is in between. */
struct rti_stream_shadow {
    rt_ray ray;
    rt_real dist;
    rt_vec3 term;
    rti_stream_node *node;
};

/* Room in st->batch_block for the batch arrays of cap rays. */
static rt_status batch_init(rti_stream *st, size_t cap)
{
    rti_batch *b = &st->rays;
    rt_real **reals[10];
    size_t i;
    char *p;
    reals[0] = &b->ox, reals[1] = &b->oy, reals[2] = &b->oz, reals[3] = &b->dx, reals[4] = &b->dy;
    reals[5] = &b->dz, reals[6] = &b->a, reals[7] = &b->inv_a, reals[8] = &b->t_min, reals[9] = &b->t_max;
    st->batch_bytes = cap * (10 * sizeof(rt_real) + 5 * sizeof(uint32_t) + sizeof(int));
    if (!(p = st->batch_block = rti_mem_alloc(st->alloc, st->batch_bytes)))
        return RT_ERR_NO_MEMORY;
    for (i = 0; i < 10; i++, p += cap * sizeof(rt_real))
        *reals[i] = (rt_real *)(void *)p;
    b->index = (uint32_t *)(void *)p;
    b->hits = b->index + cap;
    b->active = b->hits + cap;
    b->found = b->active + cap;
    b->kind = b->found + cap;
    b->part = (int *)(void *)(b->kind + cap);
    return RT_OK;
}

rt_status rti_stream_init(rti_stream *st, const rt_allocator *a, size_t batch, int max_depth)
{
    int l;
    memset(st, 0, sizeof *st);
    st->alloc = a;
    st->batch = batch;
    st->levels = max_depth + 1 < RTI_STREAM_LEVELS ? max_depth + 1 : RTI_STREAM_LEVELS;
    st->cap = 2 * batch;
    st->cap_shadows = 2 * batch;
    for (l = 0; l < st->levels; l++) {
        st->nodes[l] = rti_mem_alloc(a, (l == 0 ? batch : st->cap) * sizeof(rti_stream_node));
        if (!st->nodes[l]) {
            rti_stream_free(st);
            return RT_ERR_NO_MEMORY;
        }
    }
    st->shadows = rti_mem_alloc(a, st->cap_shadows * sizeof(rti_stream_shadow));
    /* the batch arrays hold a level or the shadows, rounded up to whole groups */
    if (!st->shadows ||
        batch_init(st, (st->cap > st->cap_shadows ? st->cap : st->cap_shadows) + RTI_BATCH_LANES) != RT_OK) {
        rti_stream_free(st);
        return RT_ERR_NO_MEMORY;
    }
    return RT_OK;
}

void rti_stream_free(rti_stream *st)
{
    int l;
    for (l = 0; l < st->levels; l++)
        rti_mem_free(st->alloc, st->nodes[l], (l == 0 ? st->batch : st->cap) * sizeof(rti_stream_node));
    rti_mem_free(st->alloc, st->shadows, st->cap_shadows * sizeof(rti_stream_shadow));
    rti_mem_free(st->alloc, st->batch_block, st->batch_bytes);
    memset(st, 0, sizeof *st);
}

/* Traces the queued shadow rays and adds the terms of those unblocked, in
 * queue order (so each node's lights in their order). */
static void shadows_flush(rti_stream *st, const rti_tracer *tr)
{
    rti_batch *b = &st->rays;
    size_t i;
    for (i = 0; i < st->n_shadows; i++)
        rti_batch_set(b, i, &st->shadows[i].ray, 0, st->shadows[i].dist);
    b->n = st->n_shadows;
    b->any = true;
    b->coherent = true;
    rti_accel_query_batch(&tr->scene->accel, b, tr->stats);
    for (i = 0; i < st->n_shadows; i++)
        if (!b->found[i])
            rti_shade_lit(&st->shadows[i].node->shade, st->shadows[i].term);
    st->n_shadows = 0;
}

/* Shades node n of level l: queues its shadow rays and its branches (into
 * level l + 1, or traced at once where the stream cannot hold them). False
 * if cancelled. */
static bool node_shade(rti_stream *st, const rti_tracer *tr, int l, rti_stream_node *n)
{
    const rt_scene *s = tr->scene;
    rti_shade *sh = &n->shade;
    size_t i;
    int b;
    rti_shade_begin(tr, &n->hit, n->ray.direction, l, n->weight, sh);
    for (i = 0; sh->lights && i < s->n_lights; i++) {
        rti_stream_shadow *q = &st->shadows[st->n_shadows];
        if (!rti_shade_light(tr, sh, &n->hit, i, &q->ray, &q->dist, &q->term))
            continue;
        if (rti_poll_stop(tr->poll))
            return false;
        q->node = n;
        if (++st->n_shadows == st->cap_shadows)
            shadows_flush(st, tr);
    }
    for (b = 0; b < sh->n_branches; b++) {
        const rti_branch *br = &sh->branch[b];
        rt_ray child;
        if (!br->traced) {
            n->branch[b] = s->ambient;
            continue;
        }
        child = rt_ray_spawn(&n->hit, br->dir);
        if (l + 1 < st->levels && st->count[l + 1] < st->cap) {
            rti_stream_node *c = &st->nodes[l + 1][st->count[l + 1]];
            c->ray = child;
            c->weight = br->weight;
            c->parent = (uint32_t)(n - st->nodes[l]);
            c->slot = b;
            st->count[l + 1]++;
        } else {
            n->branch[b] = rti_trace_ray(tr, &child, l + 1, br->weight);
        }
    }
    return true;
}

/* Intersects and shades every node of level l; false if cancelled. */
static bool level_trace(rti_stream *st, const rti_tracer *tr, int l)
{
    rti_stream_node *nodes = st->nodes[l];
    rti_batch *b = &st->rays;
    size_t i, n = st->count[l];
    if (tr->stats && l > tr->stats->deepest)
        tr->stats->deepest = l;
    for (i = 0; i < n; i++) {
        if (rti_poll_stop(tr->poll))
            return false;
        rti_batch_set(b, i, &nodes[i].ray, 0, RT_INFINITY);
    }
    b->n = n;
    b->any = false;
    b->coherent = l == 0;
    rti_accel_query_batch(&tr->scene->accel, b, tr->stats);
    for (i = 0; i < n; i++)
        if ((nodes[i].found = b->found[i] != 0))
            rti_scene_hit(tr->scene, b, i, &nodes[i].ray, &nodes[i].hit);
    for (i = 0; i < n; i++)
        if (nodes[i].found && !node_shade(st, tr, l, &nodes[i]))
            return false;
    shadows_flush(st, tr);
    return !(tr->poll && tr->poll->cancelled);
}

bool rti_stream_trace(rti_stream *st, const rti_tracer *tr, const rt_ray *rays, size_t n, rt_vec3 *out)
{
    int l, deepest;
    size_t i;
    for (l = 0; l < st->levels; l++)
        st->count[l] = 0;
    for (i = 0; i < n; i++) {
        st->nodes[0][i].ray = rays[i];
        st->nodes[0][i].weight = 1;
    }
    st->count[0] = n;
    for (l = 0; l < st->levels && st->count[l] > 0; l++)
        if (!level_trace(st, tr, l))
            return false;
    /* each node's radiance, from the deepest level up */
    deepest = l - 1;
    for (l = deepest; l >= 0; l--) {
        rti_stream_node *nodes = st->nodes[l];
        for (i = 0; i < st->count[l]; i++) {
            rt_vec3 c = nodes[i].found ? rti_shade_end(&nodes[i].shade, nodes[i].branch) : tr->scene->background;
            if (l > 0)
                st->nodes[l - 1][nodes[i].parent].branch[nodes[i].slot] = c;
            else
                out[i] = c;
        }
    }
    return true;
}
