{type = "section_loss", section = "left_tip", fraction = 0.5, t = 1, label = "tip"}
