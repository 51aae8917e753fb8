# Turns a tool's CLI11 --help text into its man page or a shell completion, so that both say exactly what
# the tool's own option definitions say. Run by cmake/cli-docs.sh at build time:
#   awk -v tool=mxlint -v output=man|bash|zsh|fish -v version=0.1.0 -v tools="mxlint mxeval ..." -f cli-docs.awk HELP.txt
#
# The --help layout CLI11 prints (and this reads):
#   description paragraphs, then "Usage: TOOL ...", then "Positionals:" and "Options:" blocks where each
#   entry is "  SPEC   DESCRIPTION" (SPEC: names, then a value name, "TEXT:{a,b}" choices, "...", Excludes:),
#   with the description on the next, deeper-indented line when SPEC is long.

function trim(s) { sub(/^[ \t]+/, "", s); sub(/[ \t]+$/, "", s); return s }

# A new entry of the current block (positional or option) from its SPEC and the description beside it.
function add_entry(spec, desc,    parts, n, i, names, rest, m) {
    sub(/ (Excludes|Needs): .*$/, "", spec)
    n = split(spec, parts, " ")
    if (block == "positionals") {
        npos++
        pos_name[npos] = parts[1]
        pos_desc[npos] = desc
        pos_many[npos] = (spec ~ /\.\.\./)
        return
    }
    nopt++
    opt_names[nopt] = parts[1]
    rest = ""
    for (i = 2; i <= n; i++) if (parts[i] != "...") rest = rest (rest == "" ? "" : " ") parts[i]
    opt_value[nopt] = rest
    opt_choices[nopt] = ""
    if (match(rest, /:\{[^}]*\}/)) {
        m = substr(rest, RSTART + 2, RLENGTH - 3)
        gsub(/,/, " ", m)
        opt_choices[nopt] = m
        opt_value[nopt] = substr(rest, 1, RSTART - 1)
    }
    opt_many[nopt] = (spec ~ /\.\.\./)
    opt_desc[nopt] = desc
}

BEGIN { block = "description"; ndesc = 0; npos = 0; nopt = 0; pending = 0 }

/^Usage: / { usage = substr($0, 8); block = "usage"; next }
/^Positionals:$/ { block = "positionals"; next }
/^Options:$/ { block = "options"; next }

block == "description" { desc_line[++ndesc] = $0; next }

(block == "positionals" || block == "options") && /^  [^ ]/ {
    line = substr($0, 3)
    if (match(line, /  +/)) {
        add_entry(substr(line, 1, RSTART - 1), trim(substr(line, RSTART + RLENGTH)))
        pending = 0
    } else {
        add_entry(trim(line), "")
        pending = 1
    }
    next
}

# A description on its own line (after a long SPEC) or the continuation of one.
(block == "positionals" || block == "options") && /^   / {
    text = trim($0)
    if (block == "positionals") pos_desc[npos] = pos_desc[npos] (pos_desc[npos] == "" ? "" : " ") text
    else opt_desc[nopt] = opt_desc[nopt] (opt_desc[nopt] == "" ? "" : " ") text
    next
}

# ---- man page ---------------------------------------------------------------------------------------------

function roff(s) {
    gsub(/\\/, "\\e", s)
    gsub(/-/, "\\-", s)
    if (s ~ /^[.']/) s = "\\&" s
    return s
}

# What NAME says: the description's first sentence (up to ". " or ": ").
function summary(    i, all, cut) {
    all = ""
    for (i = 1; i <= ndesc && desc_line[i] != ""; i++) all = all (all == "" ? "" : " ") trim(desc_line[i])
    cut = match(all, /(\. |: )/) ? substr(all, 1, RSTART - 1) : all
    sub(/\.$/, "", cut)
    return cut
}

function option_heading(i,    names, n, k, out, c) {
    n = split(opt_names[i], names, ",")
    out = ""
    for (k = 1; k <= n; k++) out = out (k > 1 ? ", " : "") "\\fB" roff(names[k]) "\\fR"
    if (opt_choices[i] != "") { c = opt_choices[i]; gsub(/ /, "|", c); out = out " {" roff(c) "}" }
    else if (opt_value[i] != "") out = out " \\fI" roff(opt_value[i]) "\\fR"
    if (opt_many[i]) out = out " ..."
    return out
}

function print_man(    i, n, verbatim, others, t) {
    printf ".TH %s 1 \"\" \"mxkit %s\" \"mxkit manual\"\n", toupper(tool), version
    print ".\\\" Generated from `" tool " --help` by cmake/cli-docs.awk; edit the tool's option text instead."
    print ".SH NAME"
    print tool " \\- " roff(summary())
    print ".SH SYNOPSIS"
    print "\\fB" tool "\\fR " roff(substr(usage, length(tool) + 2))
    print ".SH DESCRIPTION"
    verbatim = 0
    for (i = 1; i <= ndesc; i++) {
        if (desc_line[i] == "") {
            if (verbatim) { print ".fi"; verbatim = 0 }
            print ".PP"
        } else if (desc_line[i] ~ /^ /) {
            if (!verbatim) { print ".nf"; verbatim = 1 }
            print roff(desc_line[i])
        } else {
            if (verbatim) { print ".fi"; verbatim = 0 }
            print roff(desc_line[i])
        }
    }
    if (verbatim) print ".fi"
    if (npos > 0) {
        print ".SH ARGUMENTS"
        for (i = 1; i <= npos; i++) {
            print ".TP"
            print "\\fI" roff(pos_name[i]) "\\fR" (pos_many[i] ? " ..." : "")
            print roff(pos_desc[i])
        }
    }
    print ".SH OPTIONS"
    for (i = 1; i <= nopt; i++) {
        print ".TP"
        print option_heading(i)
        print roff(opt_desc[i])
    }
    print ".SH FILES"
    print ".TP"
    print "\\fI<prefix>/share/mxkit/libraries\\fR"
    print "The embedded node libraries every tool loads unless \\fB\\-\\-no\\-default\\-libraries\\fR is given."
    print ".TP"
    print "\\fI<prefix>/share/mxkit/docs\\fR, \\fI<prefix>/share/mxkit/schemas\\fR"
    print "The documentation and the JSON Schemas of the files the tools read and write."
    print ".SH SEE ALSO"
    others = ""
    n = split(tools, t, " ")
    for (i = 1; i <= n; i++) if (t[i] != tool) others = others (others == "" ? "" : ", ") "\\fB" t[i] "\\fR(1)"
    print others
}

# ---- completions ------------------------------------------------------------------------------------------

# How a value is completed: "choices", "dir", "file" or "" (nothing to propose: a number, a name).
function value_kind(i,    v) {
    if (opt_choices[i] != "") return "choices"
    v = opt_value[i]
    if (v == "") return "flag"
    if (v ~ /DIR/) return "dir"
    if (v ~ /FILE|PATH|\.mtlx/) return "file"
    return "value"
}

function positional_kind() { return usage ~ /(FILE|PATH|ARGS)/ ? "file" : "" }

function print_bash(    i, names, n, k, all, fn, pats, kind) {
    fn = "_" tool
    print "# bash completion for " tool " (mxkit " version "), generated from `" tool " --help` by cmake/cli-docs.awk."
    print fn "() {"
    print "    local cur=${COMP_WORDS[COMP_CWORD]} prev="
    print "    [ \"$COMP_CWORD\" -gt 0 ] && prev=${COMP_WORDS[COMP_CWORD-1]}"
    print "    case $prev in"
    all = ""
    for (i = 1; i <= nopt; i++) {
        n = split(opt_names[i], names, ",")
        pats = ""
        for (k = 1; k <= n; k++) { pats = pats (k > 1 ? "|" : "") names[k]; all = all " " names[k] }
        kind = value_kind(i)
        if (kind == "choices") print "        " pats ") COMPREPLY=($(compgen -W '" opt_choices[i] "' -- \"$cur\")); return ;;"
        else if (kind == "dir") print "        " pats ") COMPREPLY=($(compgen -d -- \"$cur\")); return ;;"
        else if (kind == "file") print "        " pats ") COMPREPLY=($(compgen -f -- \"$cur\")); return ;;"
        else if (kind == "value") print "        " pats ") COMPREPLY=(); return ;;"
    }
    print "    esac"
    print "    if [[ $cur == -* ]]; then"
    print "        COMPREPLY=($(compgen -W '" substr(all, 2) "' -- \"$cur\"))"
    print "    else"
    print "        COMPREPLY=($(compgen -f -- \"$cur\"))"
    print "    fi"
    print "}"
    print "complete -o filenames -F " fn " " tool
}

# Text inside a single-quoted zsh _arguments spec's [description]: quotes closed and reopened, no
# brackets or colons (they end the description and the spec's fields).
function zsh_text(s) { gsub(/'/, "'\\\\''", s); gsub(/\[/, "(", s); gsub(/\]/, ")", s); gsub(/:/, " -", s); return s }

function print_zsh(    i, names, n, k, group, action, lead, kind) {
    print "#compdef " tool
    print "# zsh completion for " tool " (mxkit " version "), generated from `" tool " --help` by cmake/cli-docs.awk."
    print "_arguments -s \\"
    for (i = 1; i <= nopt; i++) {
        n = split(opt_names[i], names, ",")
        kind = value_kind(i)
        if (kind == "choices") action = ":" zsh_text(opt_value[i]) ":(" opt_choices[i] ")"
        else if (kind == "dir") action = ":" zsh_text(opt_value[i]) ":_files -/"
        else if (kind == "file") action = ":" zsh_text(opt_value[i]) ":_files"
        else if (kind == "value") action = ":" zsh_text(opt_value[i]) ": "
        else action = ""
        lead = opt_many[i] ? "*" : ""
        if (n == 1) {
            print "  '" lead names[1] "[" zsh_text(opt_desc[i]) "]" action "' \\"
        } else {
            group = ""
            for (k = 1; k <= n; k++) group = group (k > 1 ? " " : "") names[k]
            if (lead == "") {
                printf "  '(%s)'{", group
            } else {
                printf "  '*'{"
            }
            for (k = 1; k <= n; k++) printf "%s%s", (k > 1 ? "," : ""), names[k]
            print "}'[" zsh_text(opt_desc[i]) "]" action "' \\"
        }
    }
    print "  '*:" (npos > 0 ? zsh_text(pos_name[1]) : "argument") ":_files'"
}

function fish_text(s) { gsub(/\\/, "\\\\", s); gsub(/'/, "\\'", s); return s }

function print_fish(    i, names, n, k, line, kind) {
    print "# fish completion for " tool " (mxkit " version "), generated from `" tool " --help` by cmake/cli-docs.awk."
    for (i = 1; i <= nopt; i++) {
        n = split(opt_names[i], names, ",")
        line = "complete -c " tool
        for (k = 1; k <= n; k++) {
            if (names[k] ~ /^--/) line = line " -l " substr(names[k], 3)
            else line = line " -s " substr(names[k], 2)
        }
        kind = value_kind(i)
        if (kind == "choices") line = line " -x -a '" opt_choices[i] "'"
        else if (kind == "dir") line = line " -x -a '(__fish_complete_directories)'"
        else if (kind == "file") line = line " -r -F"
        else if (kind == "value") line = line " -x"
        print line " -d '" fish_text(opt_desc[i]) "'"
    }
}

END {
    if (usage == "" || nopt == 0) {
        print "cli-docs.awk: the --help text of " tool " has no Usage: line or no options" > "/dev/stderr"
        exit 1
    }
    if (output == "man") print_man()
    else if (output == "bash") print_bash()
    else if (output == "zsh") print_zsh()
    else if (output == "fish") print_fish()
    else { print "cli-docs.awk: unknown kind '" kind "'" > "/dev/stderr"; exit 1 }
}
