/* A small streaming JSON writer: commas and nesting are tracked for the
 * caller; non-finite numbers are written as null (JSON has no NaN). */
#ifndef MGISO_JSON_H
#define MGISO_JSON_H

#include <stdbool.h>
#include <stdio.h>

#define MGI_JSON_MAX_DEPTH 16

typedef struct {
    FILE *f;
    int depth;
    bool first[MGI_JSON_MAX_DEPTH];
    bool after_key;
    int indent; /* spaces per level; 0 = compact */
} mgi_json;

void mgi_json_init(mgi_json *j, FILE *f, int indent);
void mgi_json_begin_object(mgi_json *j);
void mgi_json_end_object(mgi_json *j);
void mgi_json_begin_array(mgi_json *j);
void mgi_json_end_array(mgi_json *j);
void mgi_json_key(mgi_json *j, const char *key);
void mgi_json_number(mgi_json *j, double v);
void mgi_json_int(mgi_json *j, long long v);
void mgi_json_bool(mgi_json *j, bool v);
void mgi_json_null(mgi_json *j);
void mgi_json_string(mgi_json *j, const char *s);
/* key + value shorthands */
void mgi_json_kv_number(mgi_json *j, const char *key, double v);
void mgi_json_kv_int(mgi_json *j, const char *key, long long v);
void mgi_json_kv_string(mgi_json *j, const char *key, const char *s);
void mgi_json_kv_bool(mgi_json *j, const char *key, bool v);
/* Ends the document with a newline. */
void mgi_json_finish(mgi_json *j);

#endif
