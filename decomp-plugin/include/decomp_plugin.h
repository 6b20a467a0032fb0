/* decomp primitive-set plugins, ABI version 1.
 *
 * A plugin is a shared library exporting
 *
 *     uint32_t decomp_plugin_abi_version(void);
 *     DecompPluginTable *decomp_plugin_create(const char *config, size_t config_len);
 *
 * The host calls decomp_plugin_abi_version first, and nothing else of a library whose version is
 * not its own; it must return DECOMP_PLUGIN_ABI_VERSION and do nothing more. Then
 * decomp_plugin_create returns a table (never freed by the host except through its destroy
 * function) or NULL. The Rust side (crate decomp-plugin) has the same names, and a test holds
 * this struct's sizes and offsets against it.
 * Primitives are curves c(s), s in [0, 1], in the chord frame: c(0) = (0, 0, 0), c(1) = (1, 0, 0);
 * z = 0 in 2D. The host validates everything it receives and calls destroy exactly once. */
#ifndef DECOMP_PLUGIN_H
#define DECOMP_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#define DECOMP_PLUGIN_ABI_VERSION 1u

#define DECOMP_STATUS_OK 0        /* evaluated */
#define DECOMP_STATUS_BAD_INDEX 1 /* primitive index out of range */
#define DECOMP_STATUS_NULL 2      /* a null buffer */
#define DECOMP_STATUS_PANIC 3     /* the plugin failed inside */

typedef struct DecompPluginTable {
    uint32_t abi_version;               /* DECOMP_PLUGIN_ABI_VERSION, always first */
    uint32_t dim;                       /* 2 or 3 */
    const char *name;                   /* the set's name, NUL-terminated UTF-8 */
    double precision;                   /* brush width / shortest side of the drawing area, > 0 */
    uint32_t allows_mirror;             /* 0 or 1 */
    uint64_t len;                       /* number of primitives, > 0 */
    const char *const *primitive_names; /* len names, NUL-terminated UTF-8, unique */
    void *state;                        /* passed back to eval */
    /* Writes 3 * count doubles (x, y, z per time) for primitive `index` at times s[0..count). */
    int32_t (*eval)(const void *state, uint64_t index, const double *s, uint64_t count, double *out);
    void (*destroy)(struct DecompPluginTable *table); /* frees the table and all it points to */
    const char *error;                  /* non-NULL if construction failed: why */
} DecompPluginTable;

uint32_t decomp_plugin_abi_version(void);
DecompPluginTable *decomp_plugin_create(const char *config, size_t config_len);

#endif
