/* kind-list.h - the list of topologies, one line each: the enum value and
 * the registry entry a kind-*.c defines (struct kind, kind.h).  geom.h
 * makes the enum from it and kind.c the registry; nothing else lists
 * kinds.  An X-macro list, included with KIND defined: no include guard. */
KIND(GEOM_MACPHERSON, kind_macpherson)
KIND(GEOM_WISHBONE, kind_wishbone)
KIND(GEOM_FIVELINK, kind_fivelink)
KIND(GEOM_SEMITRAILING, kind_semitrailing)
KIND(GEOM_TRAILING, kind_trailing)
