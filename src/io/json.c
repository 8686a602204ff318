/* Streaming JSON writer. */
#include "mgiso/json.h"

#include <math.h>

void mgi_json_init(mgi_json *j, FILE *f, int indent)
{
    j->f = f;
    j->depth = 0;
    j->first[0] = true;
    j->after_key = false;
    j->indent = indent;
}

static void newline(mgi_json *j)
{
    if (!j->indent)
        return;
    fputc('\n', j->f);
    for (int i = 0; i < j->depth * j->indent; i++)
        fputc(' ', j->f);
}

/* Separator before a value or key at the current level. */
static void pre_value(mgi_json *j)
{
    if (j->after_key) {
        j->after_key = false;
        return;
    }
    if (j->depth > 0) {
        if (!j->first[j->depth])
            fputc(',', j->f);
        newline(j);
    }
    j->first[j->depth] = false;
}

static void open(mgi_json *j, char c)
{
    pre_value(j);
    fputc(c, j->f);
    if (j->depth < MGI_JSON_MAX_DEPTH - 1)
        j->depth++;
    j->first[j->depth] = true;
}

static void close(mgi_json *j, char c)
{
    bool empty = j->first[j->depth];
    if (j->depth > 0)
        j->depth--;
    if (!empty)
        newline(j);
    fputc(c, j->f);
}

void mgi_json_begin_object(mgi_json *j) { open(j, '{'); }
void mgi_json_end_object(mgi_json *j) { close(j, '}'); }
void mgi_json_begin_array(mgi_json *j) { open(j, '['); }
void mgi_json_end_array(mgi_json *j) { close(j, ']'); }

static void write_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\')
            fprintf(f, "\\%c", *p);
        else if (*p < 0x20)
            fprintf(f, "\\u%04x", *p);
        else
            fputc(*p, f);
    }
    fputc('"', f);
}

void mgi_json_key(mgi_json *j, const char *key)
{
    pre_value(j);
    write_string(j->f, key);
    fputs(j->indent ? ": " : ":", j->f);
    j->after_key = true;
}

void mgi_json_number(mgi_json *j, double v)
{
    pre_value(j);
    if (isfinite(v))
        fprintf(j->f, "%.17g", v);
    else
        fputs("null", j->f);
}

void mgi_json_int(mgi_json *j, long long v)
{
    pre_value(j);
    fprintf(j->f, "%lld", v);
}

void mgi_json_bool(mgi_json *j, bool v)
{
    pre_value(j);
    fputs(v ? "true" : "false", j->f);
}

void mgi_json_null(mgi_json *j)
{
    pre_value(j);
    fputs("null", j->f);
}

void mgi_json_string(mgi_json *j, const char *s)
{
    pre_value(j);
    write_string(j->f, s);
}

void mgi_json_kv_number(mgi_json *j, const char *key, double v)
{
    mgi_json_key(j, key);
    mgi_json_number(j, v);
}

void mgi_json_kv_int(mgi_json *j, const char *key, long long v)
{
    mgi_json_key(j, key);
    mgi_json_int(j, v);
}

void mgi_json_kv_string(mgi_json *j, const char *key, const char *s)
{
    mgi_json_key(j, key);
    mgi_json_string(j, s);
}

void mgi_json_kv_bool(mgi_json *j, const char *key, bool v)
{
    mgi_json_key(j, key);
    mgi_json_bool(j, v);
}

void mgi_json_finish(mgi_json *j)
{
    fputc('\n', j->f);
}
