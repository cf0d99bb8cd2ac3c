# placeholder until hil-log lands
