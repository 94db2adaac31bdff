/* number.h - the one grammar of numbers in commands and design files.
 *
 * Decimal only: an optional sign, digits with an optional decimal point
 * (at least one digit), an optional exponent e|E [sign] digits.  No
 * hexadecimal (0x10, 0x1p-4), no inf or nan, no spaces.  The value is the
 * nearest double, so a tiny number such as 1e-310 or 4.9e-324 is that
 * tiny double, and one below the smallest (1e-400) reads as 0.  help
 * numbers and hardpoint(5) describe it; arg_number adds the +-1e6 bound. */
#ifndef HP_NUMBER_H
#define HP_NUMBER_H

enum number_status {
	NUMBER_OK,
	NUMBER_SYNTAX,    /* not a number at all */
	NUMBER_HEX,       /* a hexadecimal number (not accepted) */
	NUMBER_INFINITE,  /* inf, nan, or too large for a double (1e400) */
};

/* *out is set only for NUMBER_OK; never a negative zero. */
enum number_status number_parse(const char *text, double *out);

#endif
