/* test_csvread.c — the CSV reader (ventcred/csv.h): the streaming reader and
 * its positions, the tokenizer's rules (byte-order mark, CRLF, blank lines,
 * quoting, blanks), header cells "name [unit]", numbers, the line and cell
 * limits, escaped excerpts in messages, the whole-table conveniences built on
 * it, and constant memory on a 2 M-row file. Fixture files go to a fresh
 * temporary directory per test. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <sys/resource.h>

#include "ventcred/csv.h"
#include "vc_test.h"

/* Writes size bytes of data to dir/name (NUL bytes allowed). */
static void write_bytes(const char *dir, const char *name, const char *data, size_t size,
                        char *path, size_t psize)
{
  snprintf(path, psize, "%s/%s", dir, name);
  FILE *fp = fopen(path, "wb");
  if (!fp || fwrite(data, 1, size, fp) != size) fail_msg("cannot write %s", path);
  fclose(fp);
}

/* Peak resident set size of this process in KiB. */
static long peak_kib(void)
{
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

/* Reading 2 M rows through the reader keeps the peak RSS within 2 MiB of
 * what the open reader holds after its first row (the whole table would be
 * 2e6 x 3 doubles = 46 MiB). Runs first, while the peak is still low. */
static void test_csv_reader_constant_memory(void **state)
{
  (void)state;
  char dir[256], path[400];
  vc_test_mkdtemp(dir, sizeof dir);
  snprintf(path, sizeof path, "%s/long.csv", dir);
  FILE *fp = fopen(path, "w");
  assert_non_null(fp);
  fputs("t [s],paw [cmH2O],flow [L/s]\n", fp);
  const long n = vc_test_full() ? 2000000 : 200000; /* valgrind: the same loop, a tenth of the rows */
  for (long i = 0; i < n; i++) fprintf(fp, "%ld.%02ld,%ld.5,-0.%03ld\n", i / 100, i % 100, i % 40, i % 1000);
  fclose(fp);
  vc_csv_reader *r;
  vc_error e;
  assert_int_equal(vc_csv_reader_open(&r, path, &e), 0);
  assert_int_equal(vc_csv_reader_next(r, &e), 1);
  long before = peak_kib();
  double sum = 0.0, x;
  int rc;
  do {
    for (size_t i = 0; i < 3; i++) {
      assert_int_equal(vc_csv_reader_number(r, i, &x, &e), 0);
      sum += x;
    }
  } while ((rc = vc_csv_reader_next(r, &e)) == 1);
  assert_int_equal(rc, 0);
  assert_int_equal(vc_csv_reader_nrow(r), n);
  assert_int_equal(vc_csv_reader_line(r), n + 1);
  long growth = peak_kib() - before;
  vc_csv_reader_close(&r);
  print_message("csvread: %ld rows, peak RSS growth %ld KiB\n", n, growth);
  assert_true(growth < 2048);
  /* t sums to sum(i/100), paw to sum(i%40 + 0.5), flow to -sum(i%1000)/1000 */
  double want = 0.01 * (double)n * (double)(n - 1) / 2.0 + (19.5 + 0.5) * (double)n -
                0.4995 * (double)n;
  VC_ASSERT_REL(sum, want, 1e-12);
  vc_test_rmdir(dir);
}

/* The streaming reader: header, names, units, positions, rows, text and
 * numbers; after an error and at the end every call returns 0. */
static void test_csv_reader_stream(void **state)
{
  (void)state;
  char dir[256], path[400];
  vc_test_mkdtemp(dir, sizeof dir);
  vc_test_write(dir, "s.csv",
                "\xEF\xBB\xBF t [s] , paw [cmH2O],\"note\"\r\n"
                "\r\n"
                "0, 5.5 ,\" a, \"\"b\"\" \"\r\n"
                "   \t \n"
                "0.01,-6e-1,x\n"
                "0.02,7\n"
                "0.03,8,y\n",
                path, sizeof path);
  vc_csv_reader *r;
  vc_error e;
  double x;
  assert_int_equal(vc_csv_reader_open(&r, path, &e), 0);
  assert_string_equal(vc_csv_reader_path(r), path);
  assert_int_equal(vc_csv_reader_ncol(r), 3);
  assert_string_equal(vc_csv_reader_header(r, 0), "t [s]");
  assert_string_equal(vc_csv_reader_name(r, 0), "t");
  assert_string_equal(vc_csv_reader_unit(r, 0), "s");
  assert_string_equal(vc_csv_reader_name(r, 1), "paw");
  assert_string_equal(vc_csv_reader_unit(r, 1), "cmH2O");
  assert_string_equal(vc_csv_reader_header(r, 2), "note");
  assert_string_equal(vc_csv_reader_unit(r, 2), "");
  assert_int_equal(vc_csv_reader_find(r, "paw"), 1);
  assert_int_equal(vc_csv_reader_find(r, "flow"), -1);
  assert_int_equal(vc_csv_reader_header_line(r), 1);
  assert_int_equal(vc_csv_reader_header_column(r, 0), 2); /* the BOM is not counted */
  assert_int_equal(vc_csv_reader_header_column(r, 1), 10);
  assert_int_equal(vc_csv_reader_header_column(r, 2), 22);
  assert_int_equal(vc_csv_reader_nrow(r), 0);
  assert_int_equal(vc_csv_reader_line(r), 1);
  assert_int_equal(vc_csv_reader_column(r, 1), 10);

  assert_int_equal(vc_csv_reader_next(r, &e), 1);
  assert_int_equal(vc_csv_reader_nrow(r), 1);
  assert_int_equal(vc_csv_reader_line(r), 3);
  assert_string_equal(vc_csv_reader_text(r, 0), "0");
  assert_string_equal(vc_csv_reader_text(r, 1), "5.5");
  assert_string_equal(vc_csv_reader_text(r, 2), " a, \"b\" "); /* blanks inside quotes kept */
  assert_int_equal(vc_csv_reader_column(r, 1), 4);
  assert_int_equal(vc_csv_reader_number(r, 1, &x, &e), 0);
  VC_ASSERT_NEAR(x, 5.5, 0.0);
  VC_ASSERT_ERROR(vc_csv_reader_number(r, 2, &x, &e), &e, VC_ESYNTAX, 3, 9,
                  "'a, \"b\"' in column 'note' is not a number");
  assert_string_equal(e.file, path);

  assert_int_equal(vc_csv_reader_next(r, &e), 1);
  assert_int_equal(vc_csv_reader_line(r), 5);
  assert_int_equal(vc_csv_reader_number(r, 1, &x, &e), 0);
  VC_ASSERT_NEAR(x, -0.6, 1e-15);
  assert_string_equal(vc_csv_reader_text(r, 2), "x");

  VC_ASSERT_ERROR(vc_csv_reader_next(r, &e), &e, VC_ESYNTAX, 6, 7,
                  "row has 2 cells, the header has 3");
  assert_int_equal(vc_csv_reader_next(r, &e), 0);
  vc_csv_reader_close(&r);
  assert_null(r);
  vc_csv_reader_close(&r);
  vc_csv_reader_close(NULL);

  vc_test_write(dir, "h.csv", "\n\t \r\n\"v [mL]\" , w\n1,2\n\n \n", path, sizeof path);
  assert_int_equal(vc_csv_reader_open(&r, path, &e), 0);
  assert_int_equal(vc_csv_reader_header_line(r), 3);
  assert_string_equal(vc_csv_reader_unit(r, 0), "mL");
  assert_int_equal(vc_csv_reader_header_column(r, 1), 12);
  assert_int_equal(vc_csv_reader_next(r, &e), 1);
  assert_int_equal(vc_csv_reader_next(r, &e), 0);
  assert_int_equal(vc_csv_reader_next(r, &e), 0);
  assert_int_equal(vc_csv_reader_line(r), 4); /* the last row, not the blank lines after it */
  vc_csv_reader_close(&r);

  r = (vc_csv_reader *)1;
  vc_test_write(dir, "e.csv", " \r\n\n", path, sizeof path);
  VC_ASSERT_ERROR(vc_csv_reader_open(&r, path, &e), &e, VC_ESYNTAX, 0, 0,
                  "is empty (expected a header row)");
  assert_null(r);
  snprintf(path, sizeof path, "%s/missing.csv", dir);
  VC_ASSERT_ERROR(vc_csv_reader_open(&r, path, &e), &e, VC_EIO, 0, 0, "No such file");
  VC_ASSERT_ERROR(vc_csv_reader_open(&r, dir, &e), &e, VC_EIO, 0, 0, "not a regular file");
  vc_test_rmdir(dir);
}

/* Header cells "name [unit]": every malformed form at its exact column. */
static void test_csv_reader_header(void **state)
{
  (void)state;
  static const struct {
    const char *text;
    int code, column;
    const char *msg;
  } bad[] = {
    {"t [s],paw [cmH2O\n", VC_ESYNTAX, 11, "unit of column 'paw' has no closing ']'"},
    {"t [s],paw] [cmH2O]\n", VC_ESYNTAX, 10, "']' without '[' in the name of column 'paw]'"},
    {"t [s] x,paw\n", VC_ESYNTAX, 7, "text after the unit of column 't' (write 'name [unit]')"},
    {"t [s[x]]\n", VC_ESYNTAX, 5, "'[' inside the unit of column 't'"},
    {"t,,x\n", VC_ESYNTAX, 3, "column 2 of the header has no name"},
    {"t, [s]\n", VC_ESYNTAX, 4, "column 2 of the header has no name"},
    {"t,paw,t [s]\n", VC_EKEY, 7, "duplicate column name 't' (also column 1)"},
  };
  char dir[256], path[400];
  vc_test_mkdtemp(dir, sizeof dir);
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    vc_csv_reader *r;
    vc_csv_text t;
    vc_error e;
    vc_test_write(dir, "h.csv", bad[i].text, path, sizeof path);
    VC_ASSERT_ERROR(vc_csv_reader_open(&r, path, &e), &e, bad[i].code, 1, bad[i].column,
                    bad[i].msg);
    assert_null(r);
    /* the text tables follow the same rules */
    VC_ASSERT_ERROR(vc_csv_read_text(path, &t, &e), &e, bad[i].code, 1, bad[i].column,
                    bad[i].msg);
    assert_null(t.header);
  }
  vc_test_rmdir(dir);
}

/* Numbers: the accepted forms, and the rejected ones at their cell. */
static void test_csv_reader_numbers(void **state)
{
  (void)state;
  char dir[256], path[400];
  vc_test_mkdtemp(dir, sizeof dir);
  vc_csv_table t;
  vc_error e;
  vc_test_write(dir, "n.csv", "x [1]\nnan\nNaN\n-inf\n+Inf\n1e5\n+.5\n\" -7.25E-1 \"\n1e-400\n",
                path, sizeof path);
  assert_int_equal(vc_csv_read(path, &t, &e), 0);
  assert_int_equal(t.nrow, 8);
  assert_true(isnan(t.data[0]) && isnan(t.data[1]));
  assert_true(isinf(t.data[2]) && t.data[2] < 0.0);
  assert_true(isinf(t.data[3]) && t.data[3] > 0.0);
  VC_ASSERT_NEAR(t.data[4], 1e5, 0.0);
  VC_ASSERT_NEAR(t.data[5], 0.5, 0.0);
  VC_ASSERT_NEAR(t.data[6], -0.725, 0.0);
  VC_ASSERT_NEAR(t.data[7], 0.0, 1e-300);
  vc_csv_table_free(&t);
  static const struct {
    const char *cell;
    int code;
    const char *msg;
  } bad[] = {
    {"infinity", VC_ESYNTAX, "'infinity' in column 'x' is not a number"},
    {"nan(1)", VC_ESYNTAX, "'nan(1)' in column 'x' is not a number"},
    {"0x1p3", VC_ESYNTAX, "'0x1p3' in column 'x' is not a number"},
    {"1..2", VC_ESYNTAX, "'1..2' in column 'x' is not a number"},
    {"e", VC_ESYNTAX, "'e' in column 'x' is not a number"},
    {"1e999", VC_ERANGE, "'1e999' in column 'x' is beyond the range of a double"},
    {"-1e999", VC_ERANGE, "'-1e999' in column 'x' is beyond the range of a double"},
    {"\"  \"", VC_ESYNTAX, "empty cell in column 'x' (expected a number)"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char text[64];
    snprintf(text, sizeof text, "t,x\n1,2\n2,%s\n", bad[i].cell);
    vc_test_write(dir, "n.csv", text, path, sizeof path);
    VC_ASSERT_ERROR(vc_csv_read(path, &t, &e), &e, bad[i].code, 3, 3, bad[i].msg);
    assert_null(t.data);
  }
  vc_test_rmdir(dir);
}

/* The tokenizer's rules and limits, through the whole-table readers. */
static void test_csv_reader_limits(void **state)
{
  (void)state;
  char dir[256], path[400];
  vc_test_mkdtemp(dir, sizeof dir);
  vc_csv_text t;
  vc_error e;
  size_t size = VC_CSV_MAX_LINE + 16;
  char *text = malloc(size);
  assert_non_null(text);
  /* a line of exactly VC_CSV_MAX_LINE bytes is read; one byte more is an error */
  memcpy(text, "a\n", 2);
  memset(text + 2, 'x', VC_CSV_MAX_LINE);
  text[2 + VC_CSV_MAX_LINE] = '\n';
  write_bytes(dir, "l.csv", text, VC_CSV_MAX_LINE + 3, path, sizeof path);
  assert_int_equal(vc_csv_read_text(path, &t, &e), 0);
  assert_int_equal(strlen(t.cells[0]), VC_CSV_MAX_LINE);
  vc_csv_text_free(&t);
  text[2 + VC_CSV_MAX_LINE] = 'x';
  text[3 + VC_CSV_MAX_LINE] = '\n';
  write_bytes(dir, "l.csv", text, VC_CSV_MAX_LINE + 4, path, sizeof path);
  VC_ASSERT_ERROR(vc_csv_read_text(path, &t, &e), &e, VC_ESYNTAX, 2, VC_CSV_MAX_LINE + 1,
                  "line is longer than 65536 bytes");
  assert_null(t.header);
  /* the same without a final line end */
  write_bytes(dir, "l.csv", text, VC_CSV_MAX_LINE + 3, path, sizeof path);
  VC_ASSERT_ERROR(vc_csv_read_text(path, &t, &e), &e, VC_ESYNTAX, 2, VC_CSV_MAX_LINE + 1,
                  "line is longer");
  free(text);

  /* VC_CSV_MAX_CELLS cells are read; one more is an error at its column */
  FILE *fp = fopen(path, "w");
  for (int i = 0; i < VC_CSV_MAX_CELLS; i++) fprintf(fp, "%sc%d", i ? "," : "", i);
  long width = ftell(fp);
  fputc('\n', fp);
  fclose(fp);
  assert_int_equal(vc_csv_read_text(path, &t, &e), 0);
  assert_int_equal(t.ncol, VC_CSV_MAX_CELLS);
  vc_csv_text_free(&t);
  fp = fopen(path, "w");
  for (int i = 0; i < VC_CSV_MAX_CELLS; i++) fprintf(fp, "%sc%d", i ? "," : "", i);
  fputs(",extra\n", fp);
  fclose(fp);
  VC_ASSERT_ERROR(vc_csv_read_text(path, &t, &e), &e, VC_ESYNTAX, 1, (int)width + 2,
                  "more than 4096 cells in a line");

  static const struct {
    const char *text;
    int line, column;
    const char *msg;
  } bad[] = {
    /* a byte-order mark after the start is content, quoted escaped */
    {"a,b\n1,\xEF\xBB\xBF" "2\n", 2, 3, "'\\xEF\\xBB\\xBF2' in column 'b' is not a number"},
    {"a,b\n1,2\"\n", 2, 4, "'\"' inside an unquoted cell"},
    {"a,b\n1,\"2\n3\"\n", 2, 3, "unterminated quoted cell (a quoted cell ends on its line)"},
    {"a,b\n1,\"2\" 3\n", 2, 7, "unexpected text after a closing quote"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    vc_csv_table n;
    vc_test_write(dir, "b.csv", bad[i].text, path, sizeof path);
    VC_ASSERT_ERROR(vc_csv_read(path, &n, &e), &e, VC_ESYNTAX, bad[i].line, bad[i].column,
                    bad[i].msg);
  }
  vc_test_rmdir(dir);
}

/* A cell that is not a number is quoted as at most 40 bytes, escaped, on one
 * line, whatever the file holds. */
static void test_csv_reader_excerpt(void **state)
{
  (void)state;
  char dir[256], path[400], text[400];
  vc_test_mkdtemp(dir, sizeof dir);
  snprintf(text, sizeof text, "t,paw\n0,\x1b[31m%0100d\\\x7f\n", 0);
  vc_test_write(dir, "x.csv", text, path, sizeof path);
  vc_csv_table t;
  vc_error e;
  VC_ASSERT_ERROR(vc_csv_read(path, &t, &e), &e, VC_ESYNTAX, 2, 3,
                  "'\\x1B[31m00000000000000000000000000000000000...' in column 'paw' is not a "
                  "number");
  assert_null(strchr(e.message, '\x1b'));
  vc_test_write(dir, "x.csv", "t,p\xc2\x9b\n0,a\tb\n", path, sizeof path);
  VC_ASSERT_ERROR(vc_csv_read(path, &t, &e), &e, VC_ESYNTAX, 2, 3,
                  "'a\\x09b' in column 'p\\xC2\\x9B' is not a number");
  vc_test_rmdir(dir);
}

static void test_csv_reader_tolerances(void **state)
{
  (void)state;
  char dir[256], path[400];
  vc_test_mkdtemp(dir, sizeof dir);
  vc_csv_table t;
  vc_error e;
  vc_test_write(dir, "crlf.csv",
                "\xEF\xBB\xBFtime [ s ] , pressure[cmH2O],\"v [mL]\"\r\n"
                "\r\n"
                "0, 5.5 ,100\r\n"
                "1,-6e-1,\"2.5\"\r\n"
                "\n",
                path, sizeof path);
  assert_int_equal(vc_csv_read(path, &t, &e), 0);
  assert_int_equal(t.ncol, 3);
  assert_int_equal(t.nrow, 2);
  assert_string_equal(t.names[0], "time");
  assert_string_equal(t.units[0], "s");
  assert_string_equal(t.names[1], "pressure");
  assert_string_equal(t.units[1], "cmH2O");
  assert_string_equal(t.names[2], "v");
  assert_string_equal(t.units[2], "mL");
  VC_ASSERT_NEAR(t.data[1], 5.5, 0.0);
  VC_ASSERT_NEAR(t.data[4], -0.6, 1e-15);
  VC_ASSERT_NEAR(t.data[5], 2.5, 0.0);
  vc_csv_table_free(&t);

  vc_test_write(dir, "header.csv", "a,b [1]", path, sizeof path);
  assert_int_equal(vc_csv_read(path, &t, &e), 0);
  assert_int_equal(t.nrow, 0);
  assert_string_equal(t.units[1], "1");
  vc_csv_table_free(&t);

  /* many rows: the table grows past its first allocation */
  snprintf(path, sizeof path, "%s/long.csv", dir);
  FILE *fp = fopen(path, "w");
  fputs("t [s],v [L]\n", fp);
  for (int i = 0; i < 1000; i++) fprintf(fp, "%d,%g\n", i, 0.001 * i);
  fclose(fp);
  assert_int_equal(vc_csv_read(path, &t, &e), 0);
  assert_int_equal(t.nrow, 1000);
  VC_ASSERT_NEAR(t.data[2 * 999 + 1], 0.999, 1e-12);
  vc_csv_table_free(&t);

  /* many columns: the cell list grows past its first allocation */
  snprintf(path, sizeof path, "%s/wide.csv", dir);
  fp = fopen(path, "w");
  for (int i = 0; i < 40; i++) fprintf(fp, "%sc%d [mL]", i ? "," : "", i);
  fputc('\n', fp);
  for (int i = 0; i < 40; i++) fprintf(fp, "%s%d.5", i ? "," : "", i);
  fputc('\n', fp);
  fclose(fp);
  assert_int_equal(vc_csv_read(path, &t, &e), 0);
  assert_int_equal(t.ncol, 40);
  assert_int_equal(vc_csv_column(&t, "c39"), 39);
  VC_ASSERT_NEAR(t.data[39], 39.5, 0.0);
  vc_csv_table_free(&t);
  vc_test_rmdir(dir);
}

static void test_csv_reader_errors(void **state)
{
  (void)state;
  static const struct {
    const char *text;
    int code, line, column;
    const char *msg;
  } bad[] = {
    {"t [s],paw [mmHg]\n0,5\n0.01,abc\n", VC_ESYNTAX, 3, 6,
     "'abc' in column 'paw' is not a number"},
    {"t,paw\n0,5\n0.01,\n", VC_ESYNTAX, 3, 6, "empty cell in column 'paw' (expected a number)"},
    {"t,paw\n0,5\n0.01\n", VC_ESYNTAX, 3, 5, "row has 1 cells, the header has 2"},
    {"t,paw\n0,5,7\n", VC_ESYNTAX, 2, 5, "row has 3 cells, the header has 2"},
    {"t,paw\n0,0x10\n", VC_ESYNTAX, 2, 3, "'0x10' in column 'paw' is not a number"},
    {"t,paw\n0,5 5\n", VC_ESYNTAX, 2, 3, "'5 5' in column 'paw' is not a number"},
    {"t,\"paw\n", VC_ESYNTAX, 1, 3, "unterminated quoted cell"},
    {"t,\"paw\" x\n", VC_ESYNTAX, 1, 9, "unexpected text after a closing quote"},
    {"t,paw,t [s]\n", VC_EKEY, 1, 7, "duplicate column name 't' (also column 1)"},
    {"t, [s]\n", VC_ESYNTAX, 1, 4, "column 2 of the header has no name"},
    {"", VC_ESYNTAX, 0, 0, "is empty (expected a header row)"},
    {"\n\r\n\n", VC_ESYNTAX, 0, 0, "is empty (expected a header row)"},
  };
  char dir[256], path[400];
  vc_test_mkdtemp(dir, sizeof dir);
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    vc_csv_table t;
    vc_error e;
    vc_test_write(dir, "bad.csv", bad[i].text, path, sizeof path);
    int rc = vc_csv_read(path, &t, &e);
    VC_ASSERT_ERROR(rc, &e, bad[i].code, bad[i].line, bad[i].column, bad[i].msg);
    assert_string_equal(e.file, path);
    assert_null(t.data);
    assert_int_equal(t.ncol, 0);
  }
  vc_csv_table t;
  vc_error e;
  /* a NUL byte inside a line */
  snprintf(path, sizeof path, "%s/nul.csv", dir);
  FILE *fp = fopen(path, "wb");
  fwrite("a,b\n1,\0\n", 1, 8, fp);
  fclose(fp);
  VC_ASSERT_ERROR(vc_csv_read(path, &t, &e), &e, VC_ESYNTAX, 2, 3, "NUL byte");
  snprintf(path, sizeof path, "%s/missing.csv", dir);
  VC_ASSERT_ERROR(vc_csv_read(path, &t, &e), &e, VC_EIO, 0, 0, "No such file or directory");
  VC_ASSERT_ERROR(vc_csv_read(dir, &t, &e), &e, VC_EIO, 0, 0, "not a regular file");
  vc_test_rmdir(dir);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_csv_reader_constant_memory),
    cmocka_unit_test(test_csv_reader_stream),
    cmocka_unit_test(test_csv_reader_header),
    cmocka_unit_test(test_csv_reader_numbers),
    cmocka_unit_test(test_csv_reader_limits),
    cmocka_unit_test(test_csv_reader_excerpt),
    cmocka_unit_test(test_csv_reader_tolerances),
    cmocka_unit_test(test_csv_reader_errors),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
