/* cmd-table.c - the command table: every command described once, as data.
 *
 * Order is the order `help` lists them in.  Later issues add their rows
 * here and their handlers in a cmd-*.c of their own. */
#include "engine.h"
#include "cmd.h"
#include "handlers.h"

static const char *const show_words[] = { "points", "params", "statics", "pose", "sweep", "steering", "optimize", "all", NULL };
static const char *const sweep_words[] = { "travel", "rack", "grid", "roll", NULL };
static const char *const export_words[] = { "csv", "points", "adams", "lsa", "optimumk", NULL };
static const char *const target_words[] = { "ackermann", "anti", "parallel", "perfect", NULL };
/* weight and plot also complete the characteristics of their flag (.charac). */
static const char *const weight_words[] = { "steer", "all", NULL };
static const char *const steer_words[] = { "table", "lock", "bump", "inner", NULL };
static const char *const plot_words[] = { "steering", "error", "geometry", "sensitivity", "tolerance", "study", NULL };
static const char *const dynamics_words[] = { "model", "step", "ramp", "sine", "csv", "bode", "plot", NULL };
static const char *const term_words[] = { "dumb", "png", "svg", "pdf", "gif", "sixel", NULL };

static const struct cmd table[] = {
	{ .name = "preset", .usage = "preset [NAME]", .min_args = 0, .max_args = 1,
	  .summary = "list the built-in designs, or load one", .flags = CMD_CHANGES | CMD_DATA,
	  .run = cmd_preset, .complete = CMPL_PRESET },
	{ .name = "load", .usage = "load FILE", .min_args = 1, .max_args = 1,
	  .summary = "replace the design by the one a design file builds", .flags = CMD_CHANGES | CMD_DATA,
	  .run = cmd_load, .complete = CMPL_FILE },
	{ .name = "save", .usage = "save [FILE]", .min_args = 0, .max_args = 1,
	  .summary = "write the design as the commands that rebuild it (atomic)",
	  .run = cmd_save, .complete = CMPL_FILE },
	{ .name = "type", .usage = "type [macpherson|wishbone|fivelink|semitrailing|trailing [build|keep]]", .min_args = 0, .max_args = 2,
	  .summary = "show or switch the topology: kept points, or the equivalent design built", .flags = CMD_CHANGES | CMD_DATA,
	  .run = cmd_type, .complete = CMPL_KIND },
	{ .name = "point", .usage = "point NAME [X Y Z | none] [TOPOLOGY]", .min_args = 1, .max_args = 5,
	  .summary = "show or set a hard point (mm, hard-point frame)", .flags = CMD_CHANGES | CMD_DATA,
	  .run = cmd_point, .complete = CMPL_POINT },
	{ .name = "move", .usage = "move NAME DX DY DZ", .min_args = 4, .max_args = 4,
	  .summary = "move a hard point by an offset (mm)", .flags = CMD_CHANGES | CMD_DATA,
	  .run = cmd_move, .complete = CMPL_POINT },
	{ .name = "set", .usage = "set NAME [VALUE...]", .min_args = 1, .max_args = 5,
	  .summary = "show or change a setting (show params lists them)", .flags = CMD_CHANGES | CMD_DATA,
	  .run = cmd_set, .complete = CMPL_PARAM },
	{ .name = "show", .usage = "show [points|params|statics|pose|sweep|steering|optimize|all|SETTING|POINT]",
	  .min_args = 0, .max_args = 1, .summary = "show the design, its statics or the last sweep",
	  .flags = CMD_DATA, .run = cmd_show, .complete = CMPL_WORDS, .words = show_words },
	{ .name = "solve", .usage = "solve [TRAVEL [RACK]]", .min_args = 0, .max_args = 2,
	  .summary = "solve one pose (mm) and print all its characteristics", .flags = CMD_DATA, .run = cmd_solve },
	{ .name = "sweep", .usage = "sweep travel|rack|grid|roll [FROM TO STEP] [rack R|travel Z]",
	  .min_args = 1, .max_args = 7, .summary = "sweep wheel travel, rack travel, both, or body roll and tabulate",
	  .flags = CMD_DATA, .run = cmd_sweep, .complete = CMPL_WORDS, .words = sweep_words },
	{ .name = "loads", .usage = "loads [CASE...] [at TRAVEL [RACK]]", .min_args = 0, .max_args = -1,
	  .summary = "static loads of every link, joint and mount under load cases, at design or a pose",
	  .flags = CMD_DATA, .run = cmd_loads },
	{ .name = "case", .usage = "case [NAME [FX FY FZ [mz M] [at contact|wheel-centre]] | delete NAME|all]",
	  .min_args = 0, .max_args = 8, .summary = "list the load cases, or define or delete one of your own (N, N.m)",
	  .flags = CMD_CHANGES | CMD_DATA, .run = cmd_case },
	{ .name = "export", .usage = "export csv FILE|- [append] | export points|adams|lsa|optimumk FILE|- [units U]",
	  .min_args = 2, .max_args = 4,
	  .summary = "write the last table as CSV, or the hard points in hardpoint's or another tool's format",
	  .run = cmd_export, .complete = CMPL_WORDS, .words = export_words },
	{ .name = "import", .usage = "import FILE [format adams|lsa|optimumk|points] [units U] [side left|right] [map NAME=POINT...]",
	  .min_args = 1, .max_args = -1,
	  .summary = "hard points from an Adams/Car, Lotus, OptimumK file or a table (format by the content)",
	  .flags = CMD_CHANGES, .run = cmd_import, .complete = CMPL_FILE },
	{ .name = "report", .usage = "report FILE", .min_args = 1, .max_args = 1,
	  .summary = "one document for a design review: design, statics, curves, steering, roll, warnings (.pdf or .html)",
	  .run = cmd_report, .complete = CMPL_FILE },
	{ .name = "target", .usage = "target [ackermann|anti|parallel|perfect [LO HI]]",
	  .min_args = 0, .max_args = 3, .summary = "show or set the steering target (perfect: blend bounds, deg)",
	  .flags = CMD_CHANGES | CMD_DATA, .run = cmd_target, .complete = CMPL_WORDS, .words = target_words },
	{ .name = "steer", .usage = "steer [table] [FROM TO STEP [travel Z]] | lock | bump [FROM TO STEP] | inner DEG [left|right]",
	  .min_args = 0, .max_args = 5, .summary = "both wheels over rack travel: angles, target, error, Ackermann %, lock",
	  .flags = CMD_DATA, .run = cmd_steer, .complete = CMPL_WORDS, .words = steer_words },
	{ .name = "dynamics", .usage = "dynamics [model] | step DEG | ramp DEG SECONDS | sine DEG HZ | csv FILE | bode [FROM TO [N]] | plot Y [compare]",
	  .min_args = 0, .max_args = 4, .summary = "steering column and rack over time and frequency, with or without hydraulic assist",
	  .run = cmd_dynamics, .complete = CMPL_WORDS, .words = dynamics_words },
	/* --- plot commands (plot, replot, term) --- */
	{ .name = "plot", .usage = "plot Y[,Y2]|steering|error [vs travel|rack|steer|roll] [FROM TO STEP] [at rack|travel V,...] [with loaded|topology|preset NAME|FILE]... [relative] [title TEXT] [points]",
	  .min_args = 1, .max_args = -1, .summary = "plot a characteristic or the steering curve through gnuplot",
	  .run = cmd_plot, .complete = CMPL_WORDS, .words = plot_words, .charac = CF_PLOT },
	{ .name = "replot", .usage = "replot", .min_args = 0, .max_args = 0,
	  .summary = "run the last plot again on the current design and terminal", .run = cmd_replot },
	{ .name = "term", .usage = "term [dumb|sixel [W H] | png|svg|pdf FILE [W H] | gif FILE [W H] [animate]]",
	  .min_args = 0, .max_args = 5,
	  .summary = "show or choose where plots go: inline (text or sixel), or a PNG, SVG, PDF or GIF file",
	  .run = cmd_term, .complete = CMPL_WORDS, .words = term_words },
	/* --- cost and optimizer commands --- */
	{ .name = "weight", .usage = "weight [NAME VALUE | NAME|all grid W1 ... W9]", .min_args = 0, .max_args = 11,
	  .summary = "cost weights: toe camber track caster kpi steer, and their interval grids",
	  .flags = CMD_CHANGES | CMD_DATA, .run = cmd_weight, .complete = CMPL_WORDS, .words = weight_words,
	  .charac = CF_COST },
	{ .name = "desired", .usage = "desired [NAME [zero | gain G | table T1 V1 T2 V2 ...]]", .min_args = 0, .max_args = 66,
	  .summary = "the desired change of a characteristic over wheel travel",
	  .flags = CMD_CHANGES | CMD_DATA, .run = cmd_desired, .complete = CMPL_WORDS, .words = weight_words,
	  .charac = CF_COST },
	{ .name = "free", .usage = "free [POINT[.x|.y|.z] [+-RANGE | LO HI]]", .min_args = 0, .max_args = 3,
	  .summary = "let the optimizer move a point or one coordinate within bounds (mm)",
	  .flags = CMD_CHANGES | CMD_DATA, .run = cmd_free, .complete = CMPL_POINT },
	{ .name = "fix", .usage = "fix POINT[.x|.y|.z] | all", .min_args = 1, .max_args = 1,
	  .summary = "keep a point or coordinate fixed (every point is fixed unless freed)",
	  .flags = CMD_CHANGES | CMD_DATA, .run = cmd_fix, .complete = CMPL_POINT },
	{ .name = "constrain", .usage = "constrain [LHS < RHS | LHS > RHS | LO < X < HI | X between LO HI]", .min_args = 0, .max_args = 5,
	  .summary = "list or add a constraint between coordinates, numbers and design statics",
	  .flags = CMD_CHANGES | CMD_DATA, .run = cmd_constrain },
	{ .name = "unconstrain", .usage = "unconstrain N | all", .min_args = 1, .max_args = 1,
	  .summary = "remove constraint N (as 'constrain' lists them), or all",
	  .flags = CMD_CHANGES | CMD_DATA, .run = cmd_unconstrain },
	{ .name = "cost", .usage = "cost", .min_args = 0, .max_args = 0,
	  .summary = "the cost of the design, by characteristic and interval", .flags = CMD_DATA, .run = cmd_cost },
	{ .name = "optimize", .alias = "optimise", .usage = "optimize [topologies] [local|global] [maxeval N] [tol MM] [starts N] [algo NAME] [minimize METRIC | minimax NAME] | apply",
	  .min_args = 0, .max_args = 14, .summary = "move the free coordinates to minimise the cost",
	  .flags = CMD_CHANGES | CMD_DATA, .run = cmd_optimize },
	/* --- design studies (metrics, sensitivity, tolerance, study) --- */
	{ .name = "metrics", .usage = "metrics [METRIC...]", .min_args = 0, .max_args = -1,
	  .summary = "the named scalar metrics of the design: bump steer, camber gain, statics, lock, cost",
	  .flags = CMD_DATA, .run = cmd_metrics, .complete = CMPL_METRIC },
	{ .name = "sensitivity", .usage = "sensitivity [free | POINT[.x|.y|.z]...] [METRIC...]",
	  .min_args = 0, .max_args = -1,
	  .summary = "d metric / d coordinate (per mm) of every hard point, ranked; export csv writes it",
	  .flags = CMD_DATA, .run = cmd_sensitivity, .complete = CMPL_METRIC },
	{ .name = "tolerance", .usage = "tolerance N [+-MM [free] | POINT[.c] +-MM ...] [normal|uniform] [seed S] [METRIC...]",
	  .min_args = 1, .max_args = -1,
	  .summary = "Monte-Carlo study of hard-point tolerances: spread of each metric, constraint breaks",
	  .flags = CMD_DATA, .run = cmd_tolerance },
	{ .name = "study", .usage = "study POINT.c FROM TO STEP [POINT.c FROM TO STEP] [METRIC...]",
	  .min_args = 4, .max_args = -1,
	  .summary = "metrics against one coordinate (or a grid of two), as a table; export csv writes it",
	  .flags = CMD_DATA, .run = cmd_study, .complete = CMPL_POINT },
	/* --- plausibility warnings (sanity.c) --- */
	{ .name = "check", .usage = "check", .min_args = 0, .max_args = 0,
	  .summary = "list the design's plausibility warnings (a ball joint above the top mount ...)",
	  .flags = CMD_DATA, .run = cmd_check },
	/* --- full-screen view (tui) --- */
	{ .name = "tui", .usage = "tui", .min_args = 0, .max_args = 0,
	  .summary = "open the full-screen view: points, statics, characteristics, cost, curve",
	  .flags = CMD_TTY, .run = cmd_tui },
	{ .name = "undo", .usage = "undo", .min_args = 0, .max_args = 0,
	  .summary = "undo the last change of the design", .run = cmd_undo },
	{ .name = "redo", .usage = "redo", .min_args = 0, .max_args = 0,
	  .summary = "redo what undo undid", .run = cmd_redo },
	{ .name = "diff", .usage = "diff [FILE | preset NAME]", .min_args = 0, .max_args = 2,
	  .summary = "the saved lines that differ from the loaded design, a file or a preset",
	  .flags = CMD_DATA, .run = cmd_diff, .complete = CMPL_FILE },
	{ .name = "compare", .usage = "compare FILE | preset NAME | topology [TYPE]", .min_args = 1, .max_args = 2,
	  .summary = "statics and characteristic ranges beside another design's, with differences",
	  .flags = CMD_DATA, .run = cmd_compare, .complete = CMPL_FILE },
	{ .name = "source", .usage = "source FILE", .min_args = 1, .max_args = 1,
	  .summary = "run the commands of a file", .run = cmd_source, .complete = CMPL_FILE },
	{ .name = "for", .usage = "for VAR in WORD... { COMMANDS } | for VAR = FROM TO STEP { COMMANDS }",
	  .min_args = 3, .max_args = -1, .summary = "run commands once per value of a variable ($VAR)",
	  .flags = CMD_DATA, .run = cmd_for },
	{ .name = "echo", .usage = "echo [TEXT...]", .min_args = 0, .max_args = -1,
	  .summary = "print a line of text", .flags = CMD_DATA, .run = cmd_echo },
	{ .name = "help", .alias = "?", .usage = "help [TOPIC | -k WORD]", .min_args = 0, .max_args = 2,
	  .summary = "list help topics, show one, or search them", .run = cmd_help,
	  .complete = CMPL_TOPIC },
	{ .name = "quit", .alias = "exit", .usage = "quit [force]", .min_args = 0, .max_args = 1,
	  .summary = "leave hardpoint (asks first if the design is unsaved)", .run = cmd_quit },
};

const struct cmd *cmd_table(size_t *n)
{
	*n = sizeof table / sizeof table[0];
	return table;
}
