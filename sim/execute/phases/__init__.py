"""The phases of a run, each over one :class:`sim.execute.executor.Execution`: homing
(:mod:`.home`), driving with fine positioning (:mod:`.drive`), a station's set-up: localise and
level (:mod:`.station`), and a brick's cycle (:mod:`.brick`)."""
