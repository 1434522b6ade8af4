robot: {links: [base]}
