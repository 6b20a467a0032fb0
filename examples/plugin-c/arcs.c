/* A decomp primitive-set plugin in C, written from decomp-plugin/include/decomp_plugin.h alone:
 * the straight line and parabolic arcs y = 4 h s (1 - s) of the heights given in the config
 * string ("0.2, -0.3"; default 0.2 and -0.2).
 *
 *   cc -shared -fPIC -O2 -I decomp-plugin/include -o libarcs_c.so examples/plugin-c/arcs.c
 *   decomp decompose letter.csv --set arcs-c.ron --allow-plugins
 *
 * with arcs-c.ron next to the library: (name: "arcs-c", source: Plugin(path: "libarcs_c.so")). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "decomp_plugin.h"

#define MAX_ARCS 32

typedef struct {
    size_t len;                      /* primitives: the line and the arcs */
    double heights[MAX_ARCS + 1];    /* heights[0] = 0: the line */
    char names[MAX_ARCS + 1][24];
    const char *name_ptrs[MAX_ARCS + 1];
} Arcs;

uint32_t decomp_plugin_abi_version(void) { return DECOMP_PLUGIN_ABI_VERSION; }

static int32_t eval(const void *state, uint64_t index, const double *s, uint64_t count, double *out) {
    const Arcs *arcs = state;
    if (arcs == NULL || (count > 0 && (s == NULL || out == NULL))) return DECOMP_STATUS_NULL;
    if (index >= arcs->len) return DECOMP_STATUS_BAD_INDEX;
    double h = arcs->heights[index];
    for (uint64_t k = 0; k < count; k++) {
        out[3 * k] = s[k];
        out[3 * k + 1] = 4.0 * h * s[k] * (1.0 - s[k]);
        out[3 * k + 2] = 0.0;
    }
    return DECOMP_STATUS_OK;
}

static void destroy(DecompPluginTable *table) {
    if (table == NULL) return;
    free(table->state);
    free(table);
}

DecompPluginTable *decomp_plugin_create(const char *config, size_t config_len) {
    DecompPluginTable *table = calloc(1, sizeof *table);
    Arcs *arcs = calloc(1, sizeof *arcs);
    if (table == NULL || arcs == NULL) {
        free(table);
        free(arcs);
        return NULL;
    }
    table->abi_version = DECOMP_PLUGIN_ABI_VERSION;
    table->destroy = destroy;
    table->state = arcs;
    /* The config is not NUL-terminated: copy it. */
    char text[512] = {0};
    if (config_len >= sizeof text) {
        table->error = "the config string is too long (at most 511 bytes)";
        return table;
    }
    if (config_len > 0) memcpy(text, config, config_len);
    arcs->len = 1;
    strcpy(arcs->names[0], "straight");
    char *cursor = text;
    while (*cursor != '\0') {
        char *end;
        double h = strtod(cursor, &end);
        if (end == cursor) {
            table->error = "the config must be heights separated by commas, e.g. \"0.2, -0.3\"";
            return table;
        }
        if (arcs->len > MAX_ARCS) {
            table->error = "at most 32 arcs";
            return table;
        }
        arcs->heights[arcs->len] = h;
        snprintf(arcs->names[arcs->len], sizeof arcs->names[0], "arc%+.2f", h);
        arcs->len++;
        cursor = end;
        while (*cursor == ' ' || *cursor == ',') cursor++;
    }
    if (arcs->len == 1) {
        arcs->heights[1] = 0.2;
        arcs->heights[2] = -0.2;
        strcpy(arcs->names[1], "arc+0.20");
        strcpy(arcs->names[2], "arc-0.20");
        arcs->len = 3;
    }
    for (size_t i = 0; i < arcs->len; i++) arcs->name_ptrs[i] = arcs->names[i];
    table->dim = 2;
    table->name = "arcs-c";
    table->precision = 0.025;
    table->allows_mirror = 0;
    table->len = arcs->len;
    table->primitive_names = arcs->name_ptrs;
    table->eval = eval;
    return table;
}
