/* a tiny stack machine interpreter with enum opcodes, jumps and a loop program */
#include <stdio.h>

enum op { PUSH, ADD, SUB, MUL, DUP, SWAP, JZ, JMP, PRINT, HALT, OVER, DROP };

struct insn {
    enum op op;
    int arg;
};

static int run(const struct insn *prog, int trace)
{
    int stack[32];
    int sp = 0;
    int pc = 0;
    int steps = 0;
    for (;;) {
        struct insn in = prog[pc++];
        steps++;
        if (trace)
            printf("pc=%d op=%d sp=%d\n", pc - 1, (int)in.op, sp);
        switch (in.op) {
        case PUSH: stack[sp++] = in.arg; break;
        case ADD: sp--; stack[sp - 1] += stack[sp]; break;
        case SUB: sp--; stack[sp - 1] -= stack[sp]; break;
        case MUL: sp--; stack[sp - 1] *= stack[sp]; break;
        case DUP: stack[sp] = stack[sp - 1]; sp++; break;
        case OVER: stack[sp] = stack[sp - 2]; sp++; break;
        case DROP: sp--; break;
        case SWAP: {
            int t = stack[sp - 1];
            stack[sp - 1] = stack[sp - 2];
            stack[sp - 2] = t;
            break;
        }
        case JZ: if (stack[--sp] == 0) pc = in.arg; break;
        case JMP: pc = in.arg; break;
        case PRINT: printf("out: %d\n", stack[sp - 1]); break;
        case HALT: return steps;
        }
    }
}

int main(void)
{
    /* (2 + 3) * 7 - 4 */
    struct insn expr[] = {
        { PUSH, 2 }, { PUSH, 3 }, { ADD, 0 }, { PUSH, 7 }, { MUL, 0 },
        { PUSH, 4 }, { SUB, 0 }, { PRINT, 0 }, { HALT, 0 }
    };
    /* factorial of 6; the stack holds: acc n */
    struct insn fact[] = {
        { PUSH, 1 }, { PUSH, 6 },           /* 0,1: acc n */
        { DUP, 0 }, { JZ, 12 },             /* 2,3: if n == 0 goto 12 */
        { SWAP, 0 }, { OVER, 0 }, { MUL, 0 }, /* 4-6: n acc*n */
        { PRINT, 0 }, { SWAP, 0 },          /* 7,8: acc n */
        { PUSH, 1 }, { SUB, 0 }, { JMP, 2 }, /* 9-11: acc n-1, loop */
        { DROP, 0 }, { PRINT, 0 }, { HALT, 0 } /* 12-14 */
    };
    int steps;
    steps = run(expr, 1);
    printf("expr steps %d\n", steps);
    steps = run(fact, 0);
    printf("factorial steps %d\n", steps);
    fact[1].arg = 3;
    fact[13].op = HALT;
    steps = run(fact, 0);
    printf("factorial(3) steps %d\n", steps);
    return steps;
}
