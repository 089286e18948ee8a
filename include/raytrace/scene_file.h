/* Scene files: the library's line-based text format (see README, "Scene files").
 *
 * Each function builds, checks and commits a new scene and hands it to the
 * caller only on success, with the render job the file describes (its
 * camera, image and render statements over rt_render_job_default) in *job
 * if job is not NULL. On failure *out is NULL, *job untouched, and *err
 * (which may be NULL) says where and what, as FILE:LINE:COLUMN and a message naming what was
 * expected and what was found. Problems of the whole file ("no objects",
 * "no camera") have line 0. RT_ERR_PARSE: the text is wrong; RT_ERR_IO: the
 * file cannot be read; RT_ERR_NO_MEMORY; RT_ERR_INVALID_ARGUMENT: a NULL out,
 * text or path. */
#ifndef RAYTRACE_SCENE_FILE_H
#define RAYTRACE_SCENE_FILE_H

#include <stddef.h>
#include <stdio.h>
#include "api.h"
#include "load_options.h"
#include "render.h"
#include "scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Parses NUL-terminated text; name is used in error messages. */
RT_API rt_status rt_scene_parse(const char *text, const char *name, rt_scene **out, rt_render_job *job, rt_error *err);

/* Parses size bytes (which may hold anything, NUL included), allocating
 * through alloc (NULL: the default). */
RT_API rt_status rt_scene_parse_buffer(const char *data, size_t size, const char *name,
                                const rt_allocator *alloc, rt_scene **out, rt_render_job *job,
                                rt_error *err);

/* Reads and parses the file at path. RT_ERR_IO if it cannot be read,
 * RT_ERR_INPUT_TOO_LARGE beyond the size limit, RT_ERR_CANCELLED if opts->cancel
 * asked to stop (err says which in each case). opts may be NULL. */
RT_API rt_status rt_scene_load(const char *path, rt_scene **out, rt_render_job *job, rt_error *err);
RT_API rt_status rt_scene_load_with(const char *path, const rt_load_options *opts, rt_scene **out,
                             rt_render_job *job, rt_error *err);

/* Reads a scene from the open stream f to its end (standard input, a pipe)
 * and parses it as rt_scene_load_with does; name stands for the file in
 * error messages, and model files are found from its directory (none: the
 * current directory). f is left open. RT_ERR_INVALID_ARGUMENT for a NULL f
 * or name. */
RT_API rt_status rt_scene_load_stream(FILE *f, const char *name, const rt_load_options *opts, rt_scene **out,
                                      rt_render_job *job, rt_error *err);

/* Writes "FILE:LINE:COLUMN: message" (or "FILE: message" without a line)
 * into buf of size n, always NUL-terminated. FILE is the name as the caller
 * gave it; pass it through rt_text_escape first if it may hold anything. */
RT_API void rt_error_format(const rt_error *err, char *buf, size_t n);

/* The n bytes at s, made safe to print, as error messages quote text:
 * printable ASCII and well-formed UTF-8 characters from U+00A0 up are kept,
 * every other byte (controls, DEL, the C1 controls U+0080..U+009F, invalid,
 * overlong or surrogate sequences, NUL) becomes \xHH. Written into buf of
 * size size (>= 4; else buf is left empty), always NUL-terminated; text that
 * does not fit is cut at a character or escape and ends with "...".
 * Returns buf. */
RT_API const char *rt_text_escape(const char *s, size_t n, char *buf, size_t size);

#ifdef __cplusplus
}
#endif

#endif
