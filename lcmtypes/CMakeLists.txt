marblebot_lcmtypes()
