"""The glue between the workflow and the package: one module per rules file, IO only.

Each task function takes its rule's inputs, outputs, params and wildcards as keywords (the
names the rule spells), reads what it is given, makes one call into the package, writes what
it is asked for, and says in the job's log what it did. Heavy imports are made inside the
functions, so each job imports only what it uses; :mod:`.deps` reads those imports to give
each rule its exact package input.
"""
